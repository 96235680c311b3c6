schema: pelorus.scenario/1
name: "ms_041"
description: "generated MS (seed 2002, index 41): OT_ing colregs CPA 158.5 m at 884 s; HO colregs CPA 32 m at 433 s; OT_ing colregs CPA 125.1 m at 775 s"
duration_s: 1130
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 44.050219, speed_mps: 5.51}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.51}
    - {north_m: 5912.494117, east_m: 5719.652525, speed_mps: 5.51}
vessels:
  - name: "OT_ing 1"
    length_m: 12.5
    width_m: 3.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3244.845369, east_m: 2109.281925, course_deg: 82.99483, speed_mps: 1.610254}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "HO 2"
    length_m: 6.2
    width_m: 1.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2991.601441, east_m: 4417.5516, course_deg: 244.559261, speed_mps: 7.015028}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "OT_ing 3"
    length_m: 28.7
    width_m: 7.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2392.536255, east_m: 1592.237423, course_deg: 67.624237, speed_mps: 2.069495}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
