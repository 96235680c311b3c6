schema: pelorus.scenario/1
name: "ms_059"
description: "generated MS (seed 1001, index 59): OT_en colregs CPA 100.4 m at 617 s; OT_en colregs CPA 163.6 m at 1163 s; OT_ing colregs CPA 89.4 m at 1417 s; OT_en non_cooperating CPA 32.1 m at 1035 s"
duration_s: 1660
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 265.419333, speed_mps: 3.92}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.92}
    - {north_m: -679.406916, east_m: -8480.02701, speed_mps: 3.92}
vessels:
  - name: "OT_en 1"
    length_m: 30.4
    width_m: 7.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3776.19416, east_m: 2191.062239, course_deg: 306.985535, speed_mps: 9.510817}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "OT_en 2"
    length_m: 7.8
    width_m: 1.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1546.093891, east_m: 1345.406714, course_deg: 280.05619, speed_mps: 5.242871}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "OT_ing 3"
    length_m: 36.3
    width_m: 11.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -90.109591, east_m: -4130.922453, course_deg: 259.392488, speed_mps: 1.013129}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "OT_en 4"
    length_m: 16.7
    width_m: 4.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1655.690259, east_m: 5209.59595, course_deg: 258.116947, speed_mps: 9.148097}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
