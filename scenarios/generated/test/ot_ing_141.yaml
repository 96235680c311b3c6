schema: pelorus.scenario/1
name: "ot_ing_141"
description: "generated OT_ing (seed 2002, index 141): OT_ing non_cooperating CPA 3.8 m at 814 s"
duration_s: 1060
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 290.477017, speed_mps: 3.48}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.48}
    - {north_m: 1990.122173, east_m: -5329.339469, speed_mps: 3.48}
vessels:
  - name: "OT_ing 1"
    length_m: 21
    width_m: 6.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1262.096874, east_m: -1850.710732, course_deg: 251.213247, speed_mps: 1.045328}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
