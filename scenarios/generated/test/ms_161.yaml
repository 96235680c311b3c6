schema: pelorus.scenario/1
name: "ms_161"
description: "generated MS (seed 2002, index 161): OT_ing non_cooperating CPA 141.8 m at 829 s; HO non_cooperating CPA 150.3 m at 833 s"
duration_s: 1080
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 109.598866, speed_mps: 4.71}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.71}
    - {north_m: -2377.146048, east_m: 6676.219807, speed_mps: 4.71}
vessels:
  - name: "OT_ing 1"
    length_m: 28
    width_m: 5.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1569.836533, east_m: 2285.989194, course_deg: 83.932309, speed_mps: 1.597536}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
  - name: "HO 2"
    length_m: 36.2
    width_m: 7.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1695.821186, east_m: 6576.820926, course_deg: 280.457308, speed_mps: 3.463157}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
