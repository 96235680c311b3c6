schema: pelorus.scenario/1
name: "ho_078"
description: "generated HO (seed 3003, index 78): HO non_cooperating CPA 232.8 m at 636 s"
duration_s: 880
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 200.861342, speed_mps: 6.92}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.92}
    - {north_m: -7559.28593, east_m: -2880.768021, speed_mps: 6.92}
vessels:
  - name: "HO 1"
    length_m: 31.1
    width_m: 6.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -6272.286882, east_m: -2015.835871, course_deg: 5.769398, speed_mps: 3.513974}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
