schema: pelorus.scenario/1
name: "ms_101"
description: "generated MS (seed 2002, index 101): HO colregs CPA 179.8 m at 361 s; CR_SO non_cooperating CPA 256.6 m at 519 s; HO colregs CPA 48.2 m at 529 s; OT_ing non_cooperating CPA 30.1 m at 1426 s"
duration_s: 1670
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 311.115667, speed_mps: 6.03}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.03}
    - {north_m: 7937.071715, east_m: -9093.415563, speed_mps: 6.03}
vessels:
  - name: "HO 1"
    length_m: 30.8
    width_m: 9.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4035.200837, east_m: -3011.57633, course_deg: 155.680955, speed_mps: 8.216272}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "CR_SO 2"
    length_m: 34.8
    width_m: 7.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1811.416772, east_m: -4431.808836, course_deg: 77.194131, speed_mps: 4.258802}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
  - name: "HO 3"
    length_m: 30.4
    width_m: 8.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3512.608872, east_m: -4681.160122, course_deg: 122.865842, speed_mps: 5.05253}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "OT_ing 4"
    length_m: 39.1
    width_m: 10.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1985.981843, east_m: -2338.050426, course_deg: 311.23165, speed_mps: 3.879056}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
