schema: pelorus.scenario/1
name: "ms_089"
description: "generated MS (seed 1001, index 89): OT_en non_cooperating CPA 227 m at 1500 s; CR_SO colregs CPA 67.5 m at 765 s; CR_SO colregs CPA 181.3 m at 758 s; HO colregs CPA 76.6 m at 700 s"
duration_s: 1740
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 268.028479, speed_mps: 3.37}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.37}
    - {north_m: -270.53633, east_m: -7859.145026, speed_mps: 3.37}
vessels:
  - name: "OT_en 1"
    length_m: 24.5
    width_m: 6.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1076.34859, east_m: 5615.924285, course_deg: 273.625252, speed_mps: 7.149261}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
  - name: "CR_SO 2"
    length_m: 30.3
    width_m: 6.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -970.253227, east_m: -3209.723813, course_deg: 38.607851, speed_mps: 1.366339}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "CR_SO 3"
    length_m: 36.9
    width_m: 9.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1537.008248, east_m: -1950.455092, course_deg: 335.35779, speed_mps: 2.296364}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "HO 4"
    length_m: 7
    width_m: 1.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -609.772095, east_m: -4345.819822, course_deg: 77.238076, speed_mps: 2.927459}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
