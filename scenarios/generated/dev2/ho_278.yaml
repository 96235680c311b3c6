schema: pelorus.scenario/1
name: "ho_278"
description: "generated HO (seed 3003, index 278): HO non_cooperating CPA 227.6 m at 479 s"
duration_s: 720
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 257.911393, speed_mps: 5.88}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.88}
    - {north_m: -1305.466215, east_m: -6095.369301, speed_mps: 5.88}
vessels:
  - name: "HO 1"
    length_m: 9.6
    width_m: 2.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -917.136563, east_m: -5236.869433, course_deg: 87.674276, speed_mps: 5.259328}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
