schema: pelorus.scenario/1
name: "ho_208"
description: "generated HO (seed 3003, index 208): HO colregs CPA 216 m at 361 s"
duration_s: 610
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 321.719458, speed_mps: 6.14}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.14}
    - {north_m: 4510.063224, east_m: -3559.346974, speed_mps: 6.14}
vessels:
  - name: "HO 1"
    length_m: 34.9
    width_m: 7.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2671.078603, east_m: -2079.654144, course_deg: 153.366021, speed_mps: 3.261894}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
