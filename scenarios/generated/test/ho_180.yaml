schema: pelorus.scenario/1
name: "ho_180"
description: "generated HO (seed 2002, index 180): HO wrong_way CPA 47.6 m at 545 s"
duration_s: 790
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 83.961904, speed_mps: 4.03}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.03}
    - {north_m: 545.271874, east_m: 5154.941733, speed_mps: 4.03}
vessels:
  - name: "HO 1"
    length_m: 35.8
    width_m: 7.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -76.043177, east_m: 3590.786728, course_deg: 284.15372, speed_mps: 2.661217}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: true
