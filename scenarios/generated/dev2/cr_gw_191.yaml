schema: pelorus.scenario/1
name: "cr_gw_191"
description: "generated CR_GW (seed 3003, index 191): CR_GW non_cooperating CPA 17.8 m at 769 s"
duration_s: 1010
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 203.673157, speed_mps: 5.22}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.22}
    - {north_m: -6660.250214, east_m: -2919.924645, speed_mps: 5.22}
vessels:
  - name: "CR_GW 1"
    length_m: 19.7
    width_m: 5.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3567.544825, east_m: -4406.412871, course_deg: 92.46185, speed_mps: 3.655164}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
