schema: pelorus.scenario/1
name: "ho_018"
description: "generated HO (seed 1001, index 18): HO wrong_way CPA 98.3 m at 306 s"
duration_s: 550
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 261.88409, speed_mps: 3.72}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.72}
    - {north_m: -571.198659, east_m: -4005.477261, speed_mps: 3.72}
vessels:
  - name: "HO 1"
    length_m: 9.7
    width_m: 2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -506.193341, east_m: -2767.789276, course_deg: 81.470493, speed_mps: 5.454693}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: true
