schema: pelorus.scenario/1
name: "cr_so_218"
description: "generated CR_SO (seed 2002, index 218): CR_SO colregs CPA 108.7 m at 595 s"
duration_s: 840
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 72.471714, speed_mps: 5.89}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.89}
    - {north_m: 2092.454542, east_m: 6625.011679, speed_mps: 5.89}
vessels:
  - name: "CR_SO 1"
    length_m: 34.4
    width_m: 8.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3617.675074, east_m: -582.573888, course_deg: 122.226589, speed_mps: 8.008717}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
