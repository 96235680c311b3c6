schema: pelorus.scenario/1
name: "ho_176"
description: "generated HO (seed 3003, index 176): HO non_cooperating CPA 254.7 m at 377 s"
duration_s: 620
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 300.64761, speed_mps: 6.86}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.86}
    - {north_m: 3187.609221, east_m: -5379.745133, speed_mps: 6.86}
vessels:
  - name: "HO 1"
    length_m: 14.6
    width_m: 3.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2174.235718, east_m: -5859.019944, course_deg: 107.141381, speed_mps: 9.807666}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
