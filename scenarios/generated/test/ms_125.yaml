schema: pelorus.scenario/1
name: "ms_125"
description: "generated MS (seed 2002, index 125): OT_en colregs CPA 240.4 m at 531 s; CR_GW non_cooperating CPA 141.1 m at 591 s"
duration_s: 840
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 63.596879, speed_mps: 7.42}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.42}
    - {north_m: 3660.994202, east_m: 7374.016361, speed_mps: 7.42}
vessels:
  - name: "OT_en 1"
    length_m: 22.7
    width_m: 6.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -360.660677, east_m: -2719.191151, course_deg: 73.338529, speed_mps: 12.298981}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "CR_GW 2"
    length_m: 23.1
    width_m: 6.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1776.252006, east_m: 4816.990937, course_deg: 347.727724, speed_mps: 6.681171}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
