schema: pelorus.scenario/1
name: "ms_083"
description: "generated MS (seed 2002, index 83): CR_SO non_cooperating CPA 179.4 m at 749 s; OT_ing colregs CPA 59.5 m at 1292 s; HO colregs CPA 129.7 m at 714 s"
duration_s: 1540
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 210.875355, speed_mps: 3.23}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.23}
    - {north_m: -5985.856261, east_m: -3578.964999, speed_mps: 3.23}
vessels:
  - name: "CR_SO 1"
    length_m: 24.1
    width_m: 5.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4084.89974, east_m: -543.073745, course_deg: 345.183923, speed_mps: 2.726896}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
  - name: "OT_ing 2"
    length_m: 23.9
    width_m: 6.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2706.359724, east_m: -913.375584, course_deg: 236.266047, speed_mps: 1.1961}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "HO 3"
    length_m: 27
    width_m: 8.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3573.776769, east_m: -2755.049272, course_deg: 47.864759, speed_mps: 3.159333}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
