schema: pelorus.scenario/1
name: "ot_ing_219"
description: "generated OT_ing (seed 2002, index 219): OT_ing wrong_way CPA 266.9 m at 1357 s"
duration_s: 1600
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 290.741876, speed_mps: 3.46}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.46}
    - {north_m: 2668.937958, east_m: -7047.557462, speed_mps: 3.46}
vessels:
  - name: "OT_ing 1"
    length_m: 8.6
    width_m: 2.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1071.566344, east_m: -2186.077387, course_deg: 291.721506, speed_mps: 1.677724}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: true
