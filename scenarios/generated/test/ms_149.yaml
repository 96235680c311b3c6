schema: pelorus.scenario/1
name: "ms_149"
description: "generated MS (seed 2002, index 149): HO colregs CPA 219.1 m at 729 s; CR_GW colregs CPA 195.4 m at 843 s; CR_SO non_cooperating CPA 214.1 m at 573 s; OT_ing non_cooperating CPA 164.1 m at 782 s"
duration_s: 1090
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 200.567738, speed_mps: 4.49}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.49}
    - {north_m: -6454.652841, east_m: -2421.997421, speed_mps: 4.49}
vessels:
  - name: "HO 1"
    length_m: 22.8
    width_m: 7.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -5352.795521, east_m: -1453.420474, course_deg: 12.989103, speed_mps: 3.131133}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "CR_GW 2"
    length_m: 8.4
    width_m: 2.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -720.596106, east_m: -5560.217776, course_deg: 122.070986, speed_mps: 5.876736}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "CR_SO 3"
    length_m: 28.6
    width_m: 8.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4700.112406, east_m: 1051.345732, course_deg: 323.146592, speed_mps: 5.074638}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
  - name: "OT_ing 4"
    length_m: 36.5
    width_m: 9.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2240.013094, east_m: -1130.107723, course_deg: 194.511459, speed_mps: 1.298963}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
