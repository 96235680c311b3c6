schema: pelorus.scenario/1
name: "ho_214"
description: "generated HO (seed 3003, index 214): HO colregs CPA 1.5 m at 312 s"
duration_s: 560
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 272.965467, speed_mps: 6.42}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.42}
    - {north_m: 289.46242, east_m: -5587.70745, speed_mps: 6.42}
vessels:
  - name: "HO 1"
    length_m: 17.7
    width_m: 4.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -528.27972, east_m: -5035.949017, course_deg: 78.272277, speed_mps: 9.94432}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
