schema: pelorus.scenario/1
name: "ot_ing_027"
description: "generated OT_ing (seed 2002, index 27): OT_ing non_cooperating CPA 62.6 m at 662 s"
duration_s: 910
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 139.562154, speed_mps: 7.92}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.92}
    - {north_m: -7007.692315, east_m: 5971.999686, speed_mps: 7.92}
vessels:
  - name: "OT_ing 1"
    length_m: 38.3
    width_m: 12.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2882.617133, east_m: 3009.338687, course_deg: 163.131602, speed_mps: 1.823486}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
