schema: pelorus.scenario/1
name: "ho_148"
description: "generated HO (seed 3003, index 148): HO colregs CPA 263.7 m at 405 s"
duration_s: 650
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 111.746426, speed_mps: 4.91}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.91}
    - {north_m: -1923.448189, east_m: 4822.034769, speed_mps: 4.91}
vessels:
  - name: "HO 1"
    length_m: 16.7
    width_m: 3.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1492.590453, east_m: 4106.459446, course_deg: 294.848748, speed_mps: 5.860272}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
