schema: pelorus.scenario/1
name: "ho_122"
description: "generated HO (seed 3003, index 122): HO wrong_way CPA 45.7 m at 545 s"
duration_s: 790
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 53.407202, speed_mps: 3.47}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.47}
    - {north_m: 2826.402544, east_m: 3806.753781, speed_mps: 3.47}
vessels:
  - name: "HO 1"
    length_m: 39.8
    width_m: 8.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3348.769374, east_m: 2342.873958, course_deg: 201.425416, speed_mps: 4.323493}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: true
