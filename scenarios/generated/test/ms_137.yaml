schema: pelorus.scenario/1
name: "ms_137"
description: "generated MS (seed 2002, index 137): OT_ing colregs CPA 99.3 m at 1133 s; CR_SO non_cooperating CPA 98 m at 522 s; OT_ing non_cooperating CPA 82.4 m at 1305 s"
duration_s: 1550
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 115.45639, speed_mps: 6.15}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.15}
    - {north_m: -4956.945136, east_m: 10412.840687, speed_mps: 6.15}
vessels:
  - name: "OT_ing 1"
    length_m: 27
    width_m: 8.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1964.668063, east_m: 4954.760283, course_deg: 130.774488, speed_mps: 1.518615}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "CR_SO 2"
    length_m: 27
    width_m: 8.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2913.668555, east_m: 4226.826459, course_deg: 196.171259, speed_mps: 8.717552}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
  - name: "OT_ing 3"
    length_m: 18.1
    width_m: 6.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3013.278901, east_m: 4373.309408, course_deg: 100.1363, speed_mps: 2.201905}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
