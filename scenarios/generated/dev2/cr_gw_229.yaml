schema: pelorus.scenario/1
name: "cr_gw_229"
description: "generated CR_GW (seed 3003, index 229): CR_GW wrong_way CPA 109.4 m at 858 s"
duration_s: 1100
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 146.688868, speed_mps: 3.31}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.31}
    - {north_m: -4714.187521, east_m: 3097.953681, speed_mps: 3.31}
vessels:
  - name: "CR_GW 1"
    length_m: 28.6
    width_m: 7.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4457.340326, east_m: -2295.019221, course_deg: 60.40666, speed_mps: 5.036202}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: true
