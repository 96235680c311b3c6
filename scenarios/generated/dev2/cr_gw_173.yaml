schema: pelorus.scenario/1
name: "cr_gw_173"
description: "generated CR_GW (seed 3003, index 173): CR_GW non_cooperating CPA 34.3 m at 345 s"
duration_s: 590
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 357.567561, speed_mps: 4.61}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.61}
    - {north_m: 4715.647189, east_m: -200.318739, speed_mps: 4.61}
vessels:
  - name: "CR_GW 1"
    length_m: 13
    width_m: 2.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2378.461308, east_m: 1510.111266, course_deg: 242.444398, speed_mps: 5.06412}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
