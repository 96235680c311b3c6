schema: pelorus.scenario/1
name: "ms_029"
description: "generated MS (seed 2002, index 29): OT_en colregs CPA 171.9 m at 1351 s; OT_ing wrong_way CPA 190.6 m at 1068 s; OT_ing colregs CPA 11.7 m at 1482 s"
duration_s: 1730
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 81.453705, speed_mps: 4.94}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.94}
    - {north_m: 1567.254803, east_m: 10429.096165, speed_mps: 4.94}
vessels:
  - name: "OT_en 1"
    length_m: 9.8
    width_m: 2.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -5150.833696, east_m: -2643.312994, course_deg: 55.62338, speed_mps: 8.150679}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "OT_ing 2"
    length_m: 32.1
    width_m: 7.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1459.436025, east_m: 1971.606182, course_deg: 103.653291, speed_mps: 3.248288}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: true
  - name: "OT_ing 3"
    length_m: 9.5
    width_m: 2.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -784.741154, east_m: 4392.444298, course_deg: 56.81086, speed_mps: 2.294225}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
