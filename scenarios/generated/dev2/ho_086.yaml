schema: pelorus.scenario/1
name: "ho_086"
description: "generated HO (seed 3003, index 86): HO colregs CPA 193.5 m at 554 s"
duration_s: 800
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 207.352708, speed_mps: 3.9}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.9}
    - {north_m: -4547.558056, east_m: -2352.470132, speed_mps: 3.9}
vessels:
  - name: "HO 1"
    length_m: 24.5
    width_m: 5.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -5086.0427, east_m: -1899.703357, course_deg: 12.629184, speed_mps: 5.969107}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
