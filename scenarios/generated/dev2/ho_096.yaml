schema: pelorus.scenario/1
name: "ho_096"
description: "generated HO (seed 3003, index 96): HO colregs CPA 166.3 m at 638 s"
duration_s: 880
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 76.065886, speed_mps: 6.82}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.82}
    - {north_m: 1926.832959, east_m: 7766.139151, speed_mps: 6.82}
vessels:
  - name: "HO 1"
    length_m: 6.1
    width_m: 2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3229.426429, east_m: 5975.910193, course_deg: 221.99677, speed_mps: 4.293514}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
