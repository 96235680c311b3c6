schema: pelorus.scenario/1
name: "ho_248"
description: "generated HO (seed 3003, index 248): HO non_cooperating CPA 175.6 m at 790 s"
duration_s: 1030
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 123.465011, speed_mps: 3.55}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.55}
    - {north_m: -3119.150526, east_m: 4718.780801, speed_mps: 3.55}
vessels:
  - name: "HO 1"
    length_m: 34.5
    width_m: 10.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4868.046665, east_m: 4244.210833, course_deg: 327.574842, speed_mps: 4.806196}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
