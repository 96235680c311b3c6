schema: pelorus.scenario/1
name: "ho_258"
description: "generated HO (seed 3003, index 258): HO colregs CPA 95.6 m at 372 s"
duration_s: 620
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 54.483231, speed_mps: 6.53}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.53}
    - {north_m: 3513.88094, east_m: 4923.230921, speed_mps: 6.53}
vessels:
  - name: "HO 1"
    length_m: 22.1
    width_m: 6.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1606.999395, east_m: 4269.458871, course_deg: 267.384833, speed_mps: 6.258344}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
