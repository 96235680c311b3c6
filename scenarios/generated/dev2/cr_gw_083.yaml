schema: pelorus.scenario/1
name: "cr_gw_083"
description: "generated CR_GW (seed 3003, index 83): CR_GW colregs CPA 253.9 m at 301 s"
duration_s: 550
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 56.412381, speed_mps: 3.77}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.77}
    - {north_m: 2253.507273, east_m: 3393.391698, speed_mps: 3.77}
vessels:
  - name: "CR_GW 1"
    length_m: 38.3
    width_m: 13.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1022.684765, east_m: 2316.275145, course_deg: 314.197937, speed_mps: 6.71363}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
