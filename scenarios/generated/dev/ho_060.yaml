schema: pelorus.scenario/1
name: "ho_060"
description: "generated HO (seed 1001, index 60): HO colregs CPA 60.6 m at 359 s"
duration_s: 600
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 87.921041, speed_mps: 3.8}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.8}
    - {north_m: 155.26436, east_m: 4277.182832, speed_mps: 3.8}
vessels:
  - name: "HO 1"
    length_m: 7
    width_m: 1.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -34.056855, east_m: 2303.158067, course_deg: 278.730937, speed_mps: 2.64587}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
