schema: pelorus.scenario/1
name: "cr_so_020"
description: "generated CR_SO (seed 2002, index 20): CR_SO colregs CPA 215.7 m at 894 s"
duration_s: 1140
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 29.582026, speed_mps: 4.12}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.12}
    - {north_m: 5823.871023, east_m: 3306.003107, speed_mps: 4.12}
vessels:
  - name: "CR_SO 1"
    length_m: 39
    width_m: 12.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2765.471141, east_m: -154.31933, course_deg: 75.833175, speed_mps: 2.026974}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
