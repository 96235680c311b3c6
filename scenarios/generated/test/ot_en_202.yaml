schema: pelorus.scenario/1
name: "ot_en_202"
description: "generated OT_en (seed 2002, index 202): OT_en non_cooperating CPA 112.3 m at 479 s"
duration_s: 720
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 293.362453, speed_mps: 7.14}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.14}
    - {north_m: 2831.658378, east_m: -6555.359294, speed_mps: 7.14}
vessels:
  - name: "OT_en 1"
    length_m: 12.3
    width_m: 2.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1563.573922, east_m: 2150.830446, course_deg: 268.784868, speed_mps: 11.176003}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
