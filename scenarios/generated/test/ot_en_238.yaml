schema: pelorus.scenario/1
name: "ot_en_238"
description: "generated OT_en (seed 2002, index 238): OT_en non_cooperating CPA 213.3 m at 926 s"
duration_s: 1170
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 89.470561, speed_mps: 4.74}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.74}
    - {north_m: 69.725672, east_m: 7545.477849, speed_mps: 4.74}
vessels:
  - name: "OT_en 1"
    length_m: 6.3
    width_m: 1.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4654.029133, east_m: -3192.601751, course_deg: 122.569367, speed_mps: 9.484766}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
