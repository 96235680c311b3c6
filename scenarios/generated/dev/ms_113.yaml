schema: pelorus.scenario/1
name: "ms_113"
description: "generated MS (seed 1001, index 113): CR_GW colregs CPA 159.9 m at 503 s; OT_ing colregs CPA 199.3 m at 667 s"
duration_s: 910
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 53.397351, speed_mps: 5.65}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.65}
    - {north_m: 4258.204994, east_m: 5733.124147, speed_mps: 5.65}
vessels:
  - name: "CR_GW 1"
    length_m: 15.1
    width_m: 3.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1169.53071, east_m: 7347.660233, course_deg: 274.159569, speed_mps: 10.051778}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "OT_ing 2"
    length_m: 7.1
    width_m: 2.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1588.985556, east_m: 2631.42953, course_deg: 45.754301, speed_mps: 1.061877}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
