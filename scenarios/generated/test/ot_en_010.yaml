schema: pelorus.scenario/1
name: "ot_en_010"
description: "generated OT_en (seed 2002, index 10): OT_en non_cooperating CPA 89.3 m at 1113 s"
duration_s: 1360
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 272.880144, speed_mps: 6.93}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.93}
    - {north_m: 574.059873, east_m: -11410.368544, speed_mps: 6.93}
vessels:
  - name: "OT_en 1"
    length_m: 16.5
    width_m: 4.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -616.425584, east_m: 2958.208244, course_deg: 274.904324, speed_mps: 9.629202}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
