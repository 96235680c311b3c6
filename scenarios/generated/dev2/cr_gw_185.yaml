schema: pelorus.scenario/1
name: "cr_gw_185"
description: "generated CR_GW (seed 3003, index 185): CR_GW non_cooperating CPA 178.2 m at 764 s"
duration_s: 1010
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 311.023043, speed_mps: 3.21}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.21}
    - {north_m: 3440.717871, east_m: -3954.879637, speed_mps: 3.21}
vessels:
  - name: "CR_GW 1"
    length_m: 25.4
    width_m: 5.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2295.917192, east_m: -1381.952569, course_deg: 219.257675, speed_mps: 1.296954}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
