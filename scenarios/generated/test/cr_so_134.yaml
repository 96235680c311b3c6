schema: pelorus.scenario/1
name: "cr_so_134"
description: "generated CR_SO (seed 2002, index 134): CR_SO colregs CPA 186.7 m at 853 s"
duration_s: 1100
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 59.361583, speed_mps: 3.71}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.71}
    - {north_m: 3098.98964, east_m: 5232.095585, speed_mps: 3.71}
vessels:
  - name: "CR_SO 1"
    length_m: 27.4
    width_m: 5.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4303.788283, east_m: -1953.768336, course_deg: 118.301713, speed_mps: 6.449872}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
