schema: pelorus.scenario/1
name: "ho_048"
description: "generated HO (seed 1001, index 48): HO non_cooperating CPA 28.4 m at 650 s"
duration_s: 900
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 31.857875, speed_mps: 5.2}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.2}
    - {north_m: 5673.724626, east_m: 3525.797622, speed_mps: 5.2}
vessels:
  - name: "HO 1"
    length_m: 32.3
    width_m: 7.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 6259.23035, east_m: 1573.053246, course_deg: 176.878795, speed_mps: 5.205385}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
