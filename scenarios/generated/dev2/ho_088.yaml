schema: pelorus.scenario/1
name: "ho_088"
description: "generated HO (seed 3003, index 88): HO non_cooperating CPA 253.8 m at 588 s"
duration_s: 830
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 230.752188, speed_mps: 4.72}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.72}
    - {north_m: -3743.922049, east_m: -4582.688888, speed_mps: 4.72}
vessels:
  - name: "HO 1"
    length_m: 31.7
    width_m: 7.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3042.566661, east_m: -5544.564902, course_deg: 65.253605, speed_mps: 6.12021}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
