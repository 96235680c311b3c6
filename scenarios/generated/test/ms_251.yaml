schema: pelorus.scenario/1
name: "ms_251"
description: "generated MS (seed 2002, index 251): CR_GW colregs CPA 22.2 m at 546 s; OT_ing colregs CPA 138.5 m at 820 s; CR_GW colregs CPA 146.7 m at 455 s"
duration_s: 1070
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 32.800103, speed_mps: 4.35}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.35}
    - {north_m: 5593.543973, east_m: 3604.807356, speed_mps: 4.35}
vessels:
  - name: "CR_GW 1"
    length_m: 28.8
    width_m: 6.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -469.964105, east_m: 2795.480839, course_deg: 328.797825, speed_mps: 5.328814}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "OT_ing 2"
    length_m: 20.7
    width_m: 5.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2840.616289, east_m: 980.167054, course_deg: 75.733907, speed_mps: 1.036351}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "CR_GW 3"
    length_m: 21.1
    width_m: 6.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -442.907582, east_m: 3767.7693, course_deg: 305.917171, speed_mps: 7.344354}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
