schema: pelorus.scenario/1
name: "ho_132"
description: "generated HO (seed 2002, index 132): HO colregs CPA 209.6 m at 532 s"
duration_s: 780
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 313.091399, speed_mps: 5.36}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.36}
    - {north_m: 4222.501018, east_m: -4513.620918, speed_mps: 5.36}
vessels:
  - name: "HO 1"
    length_m: 34.5
    width_m: 8.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2367.305711, east_m: -3071.934472, course_deg: 124.141662, speed_mps: 1.938776}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
