schema: pelorus.scenario/1
name: "ms_299"
description: "generated MS (seed 2002, index 299): OT_en colregs CPA 116.5 m at 775 s; OT_en non_cooperating CPA 246.9 m at 800 s; CR_SO colregs CPA 8.8 m at 473 s"
duration_s: 1040
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 66.910639, speed_mps: 7.25}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.25}
    - {north_m: 3741.266692, east_m: 8775.791904, speed_mps: 7.25}
vessels:
  - name: "OT_en 1"
    length_m: 15
    width_m: 3.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -5445.26805, east_m: -755.952918, course_deg: 37.170295, speed_mps: 12.405495}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "OT_en 2"
    length_m: 22.2
    width_m: 4.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -18.751101, east_m: -3023.095063, course_deg: 73.060743, speed_mps: 10.894105}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
  - name: "CR_SO 3"
    length_m: 29
    width_m: 8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4743.073678, east_m: 3719.113313, course_deg: 189.599523, speed_mps: 7.282754}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
