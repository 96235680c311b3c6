schema: pelorus.scenario/1
name: "ho_294"
description: "generated HO (seed 3003, index 294): HO colregs CPA 17.7 m at 537 s"
duration_s: 780
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 295.033178, speed_mps: 6.11}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.11}
    - {north_m: 2862.900959, east_m: -6130.240431, speed_mps: 6.11}
vessels:
  - name: "HO 1"
    length_m: 17.4
    width_m: 5.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3157.434959, east_m: -4818.253797, course_deg: 134.161285, speed_mps: 4.774853}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
