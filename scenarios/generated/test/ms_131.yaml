schema: pelorus.scenario/1
name: "ms_131"
description: "generated MS (seed 2002, index 131): CR_SO colregs CPA 189.9 m at 623 s; OT_ing colregs CPA 118.1 m at 1019 s; CR_SO colregs CPA 127.3 m at 566 s"
duration_s: 1260
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 267.263572, speed_mps: 6.26}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.26}
    - {north_m: -472.049078, east_m: -9876.325401, speed_mps: 6.26}
vessels:
  - name: "CR_SO 1"
    length_m: 22.3
    width_m: 6.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -5049.806066, east_m: -5386.223914, course_deg: 18.926946, speed_mps: 8.016886}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "OT_ing 2"
    length_m: 20.1
    width_m: 5.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1243.771869, east_m: -3280.629682, course_deg: 244.800786, speed_mps: 3.311049}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "CR_SO 3"
    length_m: 30.9
    width_m: 7.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3569.023072, east_m: -341.112946, course_deg: 315.710197, speed_mps: 8.412788}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
