schema: pelorus.scenario/1
name: "ho_054"
description: "generated HO (seed 3003, index 54): HO colregs CPA 164.4 m at 680 s"
duration_s: 920
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 291.245321, speed_mps: 4.52}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.52}
    - {north_m: 2231.569681, east_m: -5739.859521, speed_mps: 4.52}
vessels:
  - name: "HO 1"
    length_m: 12.8
    width_m: 3.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3064.879696, east_m: -5343.073971, course_deg: 131.147169, speed_mps: 4.677975}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
