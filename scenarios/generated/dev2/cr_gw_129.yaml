schema: pelorus.scenario/1
name: "cr_gw_129"
description: "generated CR_GW (seed 3003, index 129): CR_GW non_cooperating CPA 146.4 m at 347 s"
duration_s: 590
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 337.644534, speed_mps: 5.89}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.89}
    - {north_m: 5063.602132, east_m: -2082.463315, speed_mps: 5.89}
vessels:
  - name: "CR_GW 1"
    length_m: 12
    width_m: 3.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1789.486998, east_m: 2652.623404, course_deg: 269.667684, speed_mps: 9.643291}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
