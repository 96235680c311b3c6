schema: pelorus.scenario/1
name: "ho_236"
description: "generated HO (seed 3003, index 236): HO non_cooperating CPA 187.6 m at 590 s"
duration_s: 840
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 134.808063, speed_mps: 6.5}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.5}
    - {north_m: -5257.316078, east_m: 5292.657901, speed_mps: 6.5}
vessels:
  - name: "HO 1"
    length_m: 34.9
    width_m: 11.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3453.707184, east_m: 5941.23786, course_deg: 286.259334, speed_mps: 5.510938}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
