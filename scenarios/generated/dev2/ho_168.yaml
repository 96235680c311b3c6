schema: pelorus.scenario/1
name: "ho_168"
description: "generated HO (seed 3003, index 168): HO colregs CPA 209.3 m at 476 s"
duration_s: 720
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 210.151282, speed_mps: 5.67}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.67}
    - {north_m: -5259.464662, east_m: -3055.097581, speed_mps: 5.67}
vessels:
  - name: "HO 1"
    length_m: 28.6
    width_m: 8.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3321.396332, east_m: -2442.365016, course_deg: 39.588156, speed_mps: 3.006144}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
