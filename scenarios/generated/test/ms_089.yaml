schema: pelorus.scenario/1
name: "ms_089"
description: "generated MS (seed 2002, index 89): CR_GW colregs CPA 105.3 m at 439 s; OT_en colregs CPA 127.8 m at 687 s; OT_ing colregs CPA 72.7 m at 751 s"
duration_s: 1000
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 147.695675, speed_mps: 5.31}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.31}
    - {north_m: -6178.569108, east_m: 3906.582109, speed_mps: 5.31}
vessels:
  - name: "CR_GW 1"
    length_m: 25.6
    width_m: 7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2101.907955, east_m: -1017.706034, course_deg: 85.383387, speed_mps: 4.953584}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "OT_en 2"
    length_m: 16.1
    width_m: 3.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1088.867362, east_m: -2834.479284, course_deg: 130.02435, speed_mps: 9.167768}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "OT_ing 3"
    length_m: 36.6
    width_m: 7.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2162.460464, east_m: 1807.068195, course_deg: 167.914544, speed_mps: 1.709363}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
