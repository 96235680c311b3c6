schema: pelorus.scenario/1
name: "cr_gw_131"
description: "generated CR_GW (seed 3003, index 131): CR_GW non_cooperating CPA 242.6 m at 580 s"
duration_s: 830
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 50.059797, speed_mps: 4.68}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.68}
    - {north_m: 3777.712843, east_m: 4511.657017, speed_mps: 4.68}
vessels:
  - name: "CR_GW 1"
    length_m: 6.1
    width_m: 1.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -231.173085, east_m: 5656.535978, course_deg: 295.859469, speed_mps: 6.843301}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
