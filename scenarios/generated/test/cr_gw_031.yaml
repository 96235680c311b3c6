schema: pelorus.scenario/1
name: "cr_gw_031"
description: "generated CR_GW (seed 2002, index 31): CR_GW colregs CPA 133.7 m at 801 s"
duration_s: 1050
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 127.286946, speed_mps: 3.88}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.88}
    - {north_m: -3679.672632, east_m: 4832.544394, speed_mps: 3.88}
vessels:
  - name: "CR_GW 1"
    length_m: 20.8
    width_m: 5.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2834.610093, east_m: -1749.879155, course_deg: 76.10091, speed_mps: 5.279577}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
