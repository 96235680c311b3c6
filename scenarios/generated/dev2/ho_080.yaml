schema: pelorus.scenario/1
name: "ho_080"
description: "generated HO (seed 3003, index 80): HO non_cooperating CPA 81 m at 364 s"
duration_s: 610
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 140.954676, speed_mps: 3.82}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.82}
    - {north_m: -3363.040691, east_m: 2727.74437, speed_mps: 3.82}
vessels:
  - name: "HO 1"
    length_m: 23.4
    width_m: 8.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1666.553548, east_m: 2378.596646, course_deg: 288.517906, speed_mps: 4.476164}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
