schema: pelorus.scenario/1
name: "ho_242"
description: "generated HO (seed 3003, index 242): HO colregs CPA 79.2 m at 429 s"
duration_s: 670
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 302.096042, speed_mps: 5.99}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.99}
    - {north_m: 3195.107184, east_m: -5094.218976, speed_mps: 5.99}
vessels:
  - name: "HO 1"
    length_m: 9
    width_m: 2.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2047.246456, east_m: -4990.508263, course_deg: 102.091413, speed_mps: 6.787128}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
