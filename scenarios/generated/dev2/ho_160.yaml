schema: pelorus.scenario/1
name: "ho_160"
description: "generated HO (seed 3003, index 160): HO non_cooperating CPA 184 m at 623 s"
duration_s: 870
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 331.076741, speed_mps: 5.35}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.35}
    - {north_m: 5824.472696, east_m: -3218.367297, speed_mps: 5.35}
vessels:
  - name: "HO 1"
    length_m: 8.9
    width_m: 1.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3892.842148, east_m: -2038.395629, course_deg: 166.146185, speed_mps: 1.742174}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
