schema: pelorus.scenario/1
name: "ho_010"
description: "generated HO (seed 3003, index 10): HO colregs CPA 119.7 m at 369 s"
duration_s: 610
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 212.932567, speed_mps: 5.43}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.43}
    - {north_m: -4458.671752, east_m: -2888.040425, speed_mps: 5.43}
vessels:
  - name: "HO 1"
    length_m: 26
    width_m: 9.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2356.613799, east_m: -1590.743254, course_deg: 28.427838, speed_mps: 2.264452}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
