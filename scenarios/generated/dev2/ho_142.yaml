schema: pelorus.scenario/1
name: "ho_142"
description: "generated HO (seed 3003, index 142): HO non_cooperating CPA 203.3 m at 311 s"
duration_s: 560
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 138.778658, speed_mps: 7.18}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.18}
    - {north_m: -4528.66212, east_m: 3967.524675, speed_mps: 7.18}
vessels:
  - name: "HO 1"
    length_m: 31.8
    width_m: 8.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4439.018415, east_m: 2725.231185, course_deg: 339.371155, speed_mps: 9.818734}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
