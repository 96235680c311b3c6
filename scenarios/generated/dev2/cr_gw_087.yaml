schema: pelorus.scenario/1
name: "cr_gw_087"
description: "generated CR_GW (seed 3003, index 87): CR_GW non_cooperating CPA 189.1 m at 650 s"
duration_s: 890
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 313.837521, speed_mps: 4.31}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.31}
    - {north_m: 4042.035866, east_m: -4209.474417, speed_mps: 4.31}
vessels:
  - name: "CR_GW 1"
    length_m: 17.1
    width_m: 3.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 5684.318476, east_m: -1002.029451, course_deg: 192.680204, speed_mps: 5.842569}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
