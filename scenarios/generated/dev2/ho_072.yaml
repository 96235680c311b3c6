schema: pelorus.scenario/1
name: "ho_072"
description: "generated HO (seed 3003, index 72): HO non_cooperating CPA 97.1 m at 588 s"
duration_s: 830
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 261.544941, speed_mps: 6.79}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.79}
    - {north_m: -1122.704554, east_m: -7552.711366, speed_mps: 6.79}
vessels:
  - name: "HO 1"
    length_m: 14.6
    width_m: 3.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1950.340772, east_m: -5886.98239, course_deg: 52.602734, speed_mps: 4.069382}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
