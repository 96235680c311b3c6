schema: pelorus.scenario/1
name: "cr_gw_051"
description: "generated CR_GW (seed 3003, index 51): CR_GW non_cooperating CPA 247.7 m at 736 s"
duration_s: 980
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 314.218921, speed_mps: 3.59}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.59}
    - {north_m: 3848.402657, east_m: -3954.785485, speed_mps: 3.59}
vessels:
  - name: "CR_GW 1"
    length_m: 24.9
    width_m: 6.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 5957.698359, east_m: 97.896062, course_deg: 203.009139, speed_mps: 6.061967}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
