schema: pelorus.scenario/1
name: "ms_035"
description: "generated MS (seed 2002, index 35): CR_SO colregs CPA 229 m at 411 s; HO colregs CPA 117 m at 386 s; CR_SO non_cooperating CPA 127.1 m at 633 s; OT_en colregs CPA 132.6 m at 765 s"
duration_s: 1010
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 91.053716, speed_mps: 4.53}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.53}
    - {north_m: -120.918301, east_m: 6574.188076, speed_mps: 4.53}
vessels:
  - name: "CR_SO 1"
    length_m: 13.7
    width_m: 2.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2365.090167, east_m: 2492.194495, course_deg: 199.228004, speed_mps: 5.72413}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "HO 2"
    length_m: 30
    width_m: 8.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 296.897625, east_m: 3679.39436, course_deg: 256.934067, speed_mps: 5.10572}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "CR_SO 3"
    length_m: 9.2
    width_m: 2.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4477.44565, east_m: 903.957973, course_deg: 155.378301, speed_mps: 7.916265}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
  - name: "OT_en 4"
    length_m: 37.2
    width_m: 7.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4976.607846, east_m: -2557.926924, course_deg: 130.803366, speed_mps: 10.192156}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
