schema: pelorus.scenario/1
name: "ho_024"
description: "generated HO (seed 3003, index 24): HO colregs CPA 243.9 m at 610 s"
duration_s: 860
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 293.947392, speed_mps: 4.69}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.69}
    - {north_m: 2448.943049, east_m: -5514.036045, speed_mps: 4.69}
vessels:
  - name: "HO 1"
    length_m: 18.7
    width_m: 4.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2184.376542, east_m: -3592.504374, course_deg: 126.489333, speed_mps: 2.225228}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
