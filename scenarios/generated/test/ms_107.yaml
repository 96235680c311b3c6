schema: pelorus.scenario/1
name: "ms_107"
description: "generated MS (seed 2002, index 107): CR_SO non_cooperating CPA 99 m at 845 s; OT_ing colregs CPA 96.8 m at 1491 s; CR_SO non_cooperating CPA 268.8 m at 837 s; CR_GW colregs CPA 97.2 m at 715 s"
duration_s: 1740
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 63.587951, speed_mps: 3.07}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.07}
    - {north_m: 3265.805366, east_m: 6575.449988, speed_mps: 3.07}
vessels:
  - name: "CR_SO 1"
    length_m: 6.3
    width_m: 1.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3446.272713, east_m: 154.320886, course_deg: 137.809611, speed_mps: 3.648242}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
  - name: "OT_ing 2"
    length_m: 29
    width_m: 6.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2104.610546, east_m: 2435.462135, course_deg: 89.744879, speed_mps: 1.075638}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "CR_SO 3"
    length_m: 12.7
    width_m: 3.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4467.749622, east_m: 2313.741321, course_deg: 176.105275, speed_mps: 4.110863}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
  - name: "CR_GW 4"
    length_m: 21.1
    width_m: 7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -853.556639, east_m: 3811.239216, course_deg: 316.580391, speed_mps: 3.704654}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
