schema: pelorus.scenario/1
name: "ms_095"
description: "generated MS (seed 2002, index 95): OT_ing colregs CPA 21 m at 612 s; CR_GW colregs CPA 31.1 m at 603 s; HO non_cooperating CPA 35.7 m at 693 s; CR_SO colregs CPA 235.1 m at 844 s"
duration_s: 1090
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 226.626666, speed_mps: 5.12}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.12}
    - {north_m: -5206.108926, east_m: -5510.440861, speed_mps: 5.12}
vessels:
  - name: "OT_ing 1"
    length_m: 23.4
    width_m: 5.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -613.593978, east_m: -2004.157336, course_deg: 189.780717, speed_mps: 2.584564}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "CR_GW 2"
    length_m: 7.3
    width_m: 2.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 521.368416, east_m: -2232.805412, course_deg: 180.141134, speed_mps: 4.329765}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "HO 3"
    length_m: 22.8
    width_m: 6.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -5433.464845, east_m: -4413.775921, course_deg: 30.889312, speed_mps: 5.070852}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
  - name: "CR_SO 4"
    length_m: 22.3
    width_m: 5.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4652.86703, east_m: 1656.770204, course_deg: 290.969064, speed_mps: 5.80194}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
