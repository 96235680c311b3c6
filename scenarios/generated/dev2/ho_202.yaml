schema: pelorus.scenario/1
name: "ho_202"
description: "generated HO (seed 3003, index 202): HO wrong_way CPA 79 m at 777 s"
duration_s: 1020
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 42.247217, speed_mps: 7.29}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.29}
    - {north_m: 6984.858315, east_m: 6343.979505, speed_mps: 7.29}
vessels:
  - name: "HO 1"
    length_m: 25.9
    width_m: 6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 6309.78692, east_m: 4443.884568, course_deg: 198.652868, speed_mps: 2.810128}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: true
