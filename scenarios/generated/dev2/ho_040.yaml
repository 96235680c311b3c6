schema: pelorus.scenario/1
name: "ho_040"
description: "generated HO (seed 3003, index 40): HO colregs CPA 68.3 m at 368 s"
duration_s: 610
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 67.551313, speed_mps: 5.4}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.4}
    - {north_m: 2021.544972, east_m: 4892.830666, speed_mps: 5.4}
vessels:
  - name: "HO 1"
    length_m: 26.8
    width_m: 6.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1598.527676, east_m: 2695.907321, course_deg: 222.487545, speed_mps: 3.302813}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
