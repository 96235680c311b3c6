schema: pelorus.scenario/1
name: "ho_292"
description: "generated HO (seed 3003, index 292): HO colregs CPA 250.1 m at 400 s"
duration_s: 650
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 306.394544, speed_mps: 6.2}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.2}
    - {north_m: 3577.853665, east_m: -4853.850343, speed_mps: 6.2}
vessels:
  - name: "HO 1"
    length_m: 30.5
    width_m: 8.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1953.831504, east_m: -5056.397698, course_deg: 103.50905, speed_mps: 7.605385}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
