schema: pelorus.scenario/1
name: "ms_047"
description: "generated MS (seed 1001, index 47): CR_SO colregs CPA 139.5 m at 679 s; OT_ing non_cooperating CPA 41.1 m at 908 s"
duration_s: 1150
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 283.824267, speed_mps: 5.79}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.79}
    - {north_m: 2068.903139, east_m: -8407.690649, speed_mps: 5.79}
vessels:
  - name: "CR_SO 1"
    length_m: 31.4
    width_m: 6.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1249.021083, east_m: -3004.571698, course_deg: 339.355031, speed_mps: 3.642963}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "OT_ing 2"
    length_m: 25.9
    width_m: 6.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 663.063476, east_m: -3799.783477, course_deg: 296.02244, speed_mps: 1.590378}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
