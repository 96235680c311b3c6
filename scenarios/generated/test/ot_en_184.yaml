schema: pelorus.scenario/1
name: "ot_en_184"
description: "generated OT_en (seed 2002, index 184): OT_en non_cooperating CPA 95.8 m at 1446 s"
duration_s: 1690
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 134.757102, speed_mps: 3.16}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.16}
    - {north_m: -5168.395835, east_m: 5212.404114, speed_mps: 3.16}
vessels:
  - name: "OT_en 1"
    length_m: 32
    width_m: 7.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 203.48267, east_m: -5687.415084, course_deg: 110.415232, speed_mps: 6.592035}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
