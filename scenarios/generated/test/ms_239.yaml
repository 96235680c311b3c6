schema: pelorus.scenario/1
name: "ms_239"
description: "generated MS (seed 2002, index 239): CR_GW non_cooperating CPA 254.9 m at 651 s; HO colregs CPA 208.5 m at 487 s; CR_SO non_cooperating CPA 153.7 m at 536 s"
duration_s: 900
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 273.076145, speed_mps: 6.04}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.04}
    - {north_m: 399.038598, east_m: -7425.285462, speed_mps: 6.04}
vessels:
  - name: "CR_GW 1"
    length_m: 36.1
    width_m: 9.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2928.557876, east_m: -5914.557584, course_deg: 139.902757, speed_mps: 4.989965}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
  - name: "HO 2"
    length_m: 12.1
    width_m: 2.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1782.653673, east_m: -7256.770726, course_deg: 108.03344, speed_mps: 9.429632}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "CR_SO 3"
    length_m: 6.8
    width_m: 1.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4644.540451, east_m: -1497.439218, course_deg: 338.807792, speed_mps: 9.72169}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
