schema: pelorus.scenario/1
name: "ho_036"
description: "generated HO (seed 1001, index 36): HO colregs CPA 83.1 m at 480 s"
duration_s: 720
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 185.291176, speed_mps: 6.31}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.31}
    - {north_m: -6515.318845, east_m: -603.39588, speed_mps: 6.31}
vessels:
  - name: "HO 1"
    length_m: 14
    width_m: 4.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -5354.623577, east_m: 560.253823, course_deg: 342.149003, speed_mps: 5.146116}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
