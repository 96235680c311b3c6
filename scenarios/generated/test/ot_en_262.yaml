schema: pelorus.scenario/1
name: "ot_en_262"
description: "generated OT_en (seed 2002, index 262): OT_en non_cooperating CPA 7.3 m at 815 s"
duration_s: 1060
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 174.169312, speed_mps: 5.68}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.68}
    - {north_m: -7979.30391, east_m: 814.826208, speed_mps: 5.68}
vessels:
  - name: "OT_en 1"
    length_m: 32.7
    width_m: 7.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2865.876532, east_m: -484.40317, course_deg: 172.774238, speed_mps: 9.239993}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
