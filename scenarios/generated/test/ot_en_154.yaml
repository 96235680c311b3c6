schema: pelorus.scenario/1
name: "ot_en_154"
description: "generated OT_en (seed 2002, index 154): OT_en non_cooperating CPA 232 m at 1049 s"
duration_s: 1290
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 26.915289, speed_mps: 4.37}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.37}
    - {north_m: 6810.003009, east_m: 3457.196886, speed_mps: 4.37}
vessels:
  - name: "OT_en 1"
    length_m: 19.4
    width_m: 5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2364.777023, east_m: -3050.075603, course_deg: 36.882606, speed_mps: 7.898362}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
