schema: pelorus.scenario/1
name: "ho_222"
description: "generated HO (seed 3003, index 222): HO non_cooperating CPA 32.4 m at 634 s"
duration_s: 880
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 203.462645, speed_mps: 6.53}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.53}
    - {north_m: -7105.926474, east_m: -3084.237653, speed_mps: 6.53}
vessels:
  - name: "HO 1"
    length_m: 29.3
    width_m: 8.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -5592.565399, east_m: -1347.465849, course_deg: 351.374247, speed_mps: 2.844382}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
