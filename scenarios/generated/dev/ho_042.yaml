schema: pelorus.scenario/1
name: "ho_042"
description: "generated HO (seed 1001, index 42): HO colregs CPA 65.6 m at 373 s"
duration_s: 620
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 245.410902, speed_mps: 5.85}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.85}
    - {north_m: -2341.438479, east_m: -5116.717195, speed_mps: 5.85}
vessels:
  - name: "HO 1"
    length_m: 21.7
    width_m: 7.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -662.409652, east_m: -5015.844338, course_deg: 95.844854, speed_mps: 8.185875}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
