schema: pelorus.scenario/1
name: "cr_gw_073"
description: "generated CR_GW (seed 2002, index 73): CR_GW non_cooperating CPA 116.4 m at 763 s"
duration_s: 1010
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 51.523184, speed_mps: 3.48}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.48}
    - {north_m: 3431.297051, east_m: 4317.316248, speed_mps: 3.48}
vessels:
  - name: "CR_GW 1"
    length_m: 6.4
    width_m: 1.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 376.212214, east_m: 5622.176381, course_deg: 288.189083, speed_mps: 4.870809}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
