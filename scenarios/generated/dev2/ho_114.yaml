schema: pelorus.scenario/1
name: "ho_114"
description: "generated HO (seed 3003, index 114): HO colregs CPA 99.2 m at 409 s"
duration_s: 650
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 169.550995, speed_mps: 6.83}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.83}
    - {north_m: -6332.711918, east_m: 1167.869863, speed_mps: 6.83}
vessels:
  - name: "HO 1"
    length_m: 37.5
    width_m: 12
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -5295.778163, east_m: 187.919735, course_deg: 9.308828, speed_mps: 6.316602}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
