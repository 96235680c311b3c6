schema: pelorus.scenario/1
name: "ot_en_010"
description: "generated OT_en (seed 1001, index 10): OT_en non_cooperating CPA 239.2 m at 671 s"
duration_s: 920
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 81.10359, speed_mps: 4.21}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.21}
    - {north_m: 908.281438, east_m: 5802.542811, speed_mps: 4.21}
vessels:
  - name: "OT_en 1"
    length_m: 39.4
    width_m: 11.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2768.080504, east_m: -3131.724048, course_deg: 109.451033, speed_mps: 9.596792}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
