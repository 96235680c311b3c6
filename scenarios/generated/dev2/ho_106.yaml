schema: pelorus.scenario/1
name: "ho_106"
description: "generated HO (seed 3003, index 106): HO non_cooperating CPA 53.2 m at 624 s"
duration_s: 870
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 120.297783, speed_mps: 4.81}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.81}
    - {north_m: -3120.145342, east_m: 5339.963215, speed_mps: 4.81}
vessels:
  - name: "HO 1"
    length_m: 31.6
    width_m: 7.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3960.991539, east_m: 5199.758883, course_deg: 314.01964, speed_mps: 5.737381}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
