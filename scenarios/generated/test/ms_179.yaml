schema: pelorus.scenario/1
name: "ms_179"
description: "generated MS (seed 2002, index 179): OT_ing colregs CPA 41.5 m at 1138 s; CR_GW colregs CPA 77.1 m at 637 s; CR_GW colregs CPA 101.1 m at 499 s; OT_en wrong_way CPA 275.8 m at 1498 s"
duration_s: 1740
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 354.088136, speed_mps: 6.56}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.56}
    - {north_m: 13343.055652, east_m: -1381.66321, speed_mps: 6.56}
vessels:
  - name: "OT_ing 1"
    length_m: 35.1
    width_m: 7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1701.682694, east_m: 1448.391287, course_deg: 338.652143, speed_mps: 5.42661}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "CR_GW 2"
    length_m: 37.1
    width_m: 8.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3265.201292, east_m: 5606.062372, course_deg: 278.95988, speed_mps: 9.655232}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "CR_GW 3"
    length_m: 9.7
    width_m: 1.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2489.694312, east_m: 4583.53421, course_deg: 279.779963, speed_mps: 10.100731}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "OT_en 4"
    length_m: 22.9
    width_m: 5.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4229.450142, east_m: 6684.487409, course_deg: 330.354133, speed_mps: 10.572982}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: true
