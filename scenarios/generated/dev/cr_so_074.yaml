schema: pelorus.scenario/1
name: "cr_so_074"
description: "generated CR_SO (seed 1001, index 74): CR_SO colregs CPA 202.6 m at 809 s"
duration_s: 1050
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 143.819781, speed_mps: 7.19}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.19}
    - {north_m: -7708.014202, east_m: 5637.328029, speed_mps: 7.19}
vessels:
  - name: "CR_SO 1"
    length_m: 29.2
    width_m: 9.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3245.555029, east_m: 6210.690745, course_deg: 244.532611, speed_mps: 3.662822}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
