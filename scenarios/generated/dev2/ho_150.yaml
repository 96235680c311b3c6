schema: pelorus.scenario/1
name: "ho_150"
description: "generated HO (seed 3003, index 150): HO colregs CPA 88.5 m at 740 s"
duration_s: 990
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 331.026516, speed_mps: 4.8}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.8}
    - {north_m: 5906.946526, east_m: -3270.70126, speed_mps: 4.8}
vessels:
  - name: "HO 1"
    length_m: 25.3
    width_m: 5.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 5654.283949, east_m: -4639.337889, course_deg: 132.390598, speed_mps: 5.2093}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
