schema: pelorus.scenario/1
name: "ho_108"
description: "generated HO (seed 2002, index 108): HO non_cooperating CPA 191 m at 454 s"
duration_s: 700
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 26.836267, speed_mps: 3.09}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.09}
    - {north_m: 3714.645921, east_m: 1879.354858, speed_mps: 3.09}
vessels:
  - name: "HO 1"
    length_m: 17.9
    width_m: 6.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2075.226868, east_m: 1187.534949, course_deg: 202.864678, speed_mps: 2.168106}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
