schema: pelorus.scenario/1
name: "ho_234"
description: "generated HO (seed 2002, index 234): HO wrong_way CPA 155 m at 602 s"
duration_s: 850
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 270.770267, speed_mps: 5.66}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.66}
    - {north_m: 91.562277, east_m: -6810.384523, speed_mps: 5.66}
vessels:
  - name: "HO 1"
    length_m: 31.6
    width_m: 8.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 32.552852, east_m: -7493.929524, course_deg: 91.987825, speed_mps: 6.786087}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: true
