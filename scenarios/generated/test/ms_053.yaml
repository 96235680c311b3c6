schema: pelorus.scenario/1
name: "ms_053"
description: "generated MS (seed 2002, index 53): OT_en non_cooperating CPA 90.1 m at 955 s; OT_ing colregs CPA 143.9 m at 1205 s; CR_SO colregs CPA 179.1 m at 646 s"
duration_s: 1450
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 29.832472, speed_mps: 5.06}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.06}
    - {north_m: 8099.694904, east_m: 4644.837076, speed_mps: 5.06}
vessels:
  - name: "OT_en 1"
    length_m: 18.1
    width_m: 4.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3577.854048, east_m: -818.744944, course_deg: 23.134202, speed_mps: 8.821553}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
  - name: "OT_ing 2"
    length_m: 29.1
    width_m: 7.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1676.523266, east_m: 2640.095077, course_deg: 7.741638, speed_mps: 2.926625}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "CR_SO 3"
    length_m: 8
    width_m: 1.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4413.4121, east_m: -2608.793007, course_deg: 108.652318, speed_mps: 7.164194}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
