schema: pelorus.scenario/1
name: "ho_264"
description: "generated HO (seed 3003, index 264): HO colregs CPA 163 m at 370 s"
duration_s: 610
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 74.207942, speed_mps: 7.66}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.66}
    - {north_m: 1815.927223, east_m: 6420.747548, speed_mps: 7.66}
vessels:
  - name: "HO 1"
    length_m: 19.3
    width_m: 5.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3212.617691, east_m: 5372.733962, course_deg: 224.783086, speed_mps: 9.828817}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
