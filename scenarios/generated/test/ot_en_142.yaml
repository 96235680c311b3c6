schema: pelorus.scenario/1
name: "ot_en_142"
description: "generated OT_en (seed 2002, index 142): OT_en non_cooperating CPA 3.1 m at 998 s"
duration_s: 1240
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 325.146117, speed_mps: 3.47}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.47}
    - {north_m: 5172.154137, east_m: -3601.959109, speed_mps: 3.47}
vessels:
  - name: "OT_en 1"
    length_m: 10.1
    width_m: 3.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2535.101138, east_m: 1071.197434, course_deg: 330.463964, speed_mps: 6.194899}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
