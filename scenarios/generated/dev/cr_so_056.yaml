schema: pelorus.scenario/1
name: "cr_so_056"
description: "generated CR_SO (seed 1001, index 56): CR_SO colregs CPA 131.3 m at 795 s"
duration_s: 1040
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 214.425364, speed_mps: 5.01}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.01}
    - {north_m: -5947.594445, east_m: -4076.271394, speed_mps: 5.01}
vessels:
  - name: "CR_SO 1"
    length_m: 17.8
    width_m: 4.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4794.344616, east_m: 610.18448, course_deg: 299.101355, speed_mps: 3.931631}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
