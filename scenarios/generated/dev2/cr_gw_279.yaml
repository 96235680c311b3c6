schema: pelorus.scenario/1
name: "cr_gw_279"
description: "generated CR_GW (seed 3003, index 279): CR_GW wrong_way CPA 222.9 m at 732 s"
duration_s: 980
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 202.845342, speed_mps: 6.13}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.13}
    - {north_m: -7379.269095, east_m: -3108.832963, speed_mps: 6.13}
vessels:
  - name: "CR_GW 1"
    length_m: 15.3
    width_m: 3.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3593.230088, east_m: -2871.003835, course_deg: 117.986774, speed_mps: 2.005624}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: true
