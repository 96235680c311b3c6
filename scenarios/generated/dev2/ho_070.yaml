schema: pelorus.scenario/1
name: "ho_070"
description: "generated HO (seed 3003, index 70): HO colregs CPA 195.8 m at 318 s"
duration_s: 560
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 204.529765, speed_mps: 6.57}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.57}
    - {north_m: -5166.627858, east_m: -2357.810259, speed_mps: 6.57}
vessels:
  - name: "HO 1"
    length_m: 15.1
    width_m: 4.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4304.918449, east_m: -744.823947, course_deg: 352.548557, speed_mps: 7.692909}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
