schema: pelorus.scenario/1
name: "cr_gw_029"
description: "generated CR_GW (seed 3003, index 29): CR_GW non_cooperating CPA 68.4 m at 594 s"
duration_s: 840
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 165.275037, speed_mps: 4.04}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.04}
    - {north_m: -5216.458537, east_m: 1370.941753, speed_mps: 4.04}
vessels:
  - name: "CR_GW 1"
    length_m: 10.4
    width_m: 3.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2283.742336, east_m: -190.049972, course_deg: 92.896432, speed_mps: 1.463258}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
