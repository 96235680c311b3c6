schema: pelorus.scenario/1
name: "ho_194"
description: "generated HO (seed 3003, index 194): HO non_cooperating CPA 4.5 m at 545 s"
duration_s: 790
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 132.619143, speed_mps: 4.46}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.46}
    - {north_m: -3740.014902, east_m: 4064.50933, speed_mps: 4.46}
vessels:
  - name: "HO 1"
    length_m: 35.9
    width_m: 11.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3167.831872, east_m: 4458.339287, course_deg: 299.604193, speed_mps: 5.63916}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
