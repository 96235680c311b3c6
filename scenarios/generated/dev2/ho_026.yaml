schema: pelorus.scenario/1
name: "ho_026"
description: "generated HO (seed 3003, index 26): HO non_cooperating CPA 204.3 m at 824 s"
duration_s: 1070
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 149.773171, speed_mps: 3.62}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.62}
    - {north_m: -5074.847628, east_m: 2956.814014, speed_mps: 3.62}
vessels:
  - name: "HO 1"
    length_m: 32.8
    width_m: 9.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -5374.193679, east_m: 2795.911381, course_deg: 338.960042, speed_mps: 3.749193}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
