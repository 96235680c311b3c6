schema: pelorus.scenario/1
name: "ms_041"
description: "generated MS (seed 1001, index 41): CR_SO colregs CPA 79.3 m at 450 s; OT_en colregs CPA 196.7 m at 619 s"
duration_s: 860
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 328.780793, speed_mps: 4.92}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.92}
    - {north_m: 5328.863406, east_m: -3229.716434, speed_mps: 4.92}
vessels:
  - name: "CR_SO 1"
    length_m: 24
    width_m: 6.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -703.204019, east_m: -2325.738339, course_deg: 23.343866, speed_mps: 6.466816}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "OT_en 2"
    length_m: 25.1
    width_m: 7.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3295.846266, east_m: 2840.200738, course_deg: 324.698036, speed_mps: 11.917883}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
