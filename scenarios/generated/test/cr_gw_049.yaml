schema: pelorus.scenario/1
name: "cr_gw_049"
description: "generated CR_GW (seed 2002, index 49): CR_GW wrong_way CPA 155.6 m at 693 s"
duration_s: 940
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 21.369741, speed_mps: 3.28}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.28}
    - {north_m: 4733.721785, east_m: 1852.241966, speed_mps: 3.28}
vessels:
  - name: "CR_GW 1"
    length_m: 13.7
    width_m: 4.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -282.948931, east_m: 4039.999259, course_deg: 304.917345, speed_mps: 5.657355}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: true
