schema: pelorus.scenario/1
name: "cr_so_014"
description: "generated CR_SO (seed 2002, index 14): CR_SO colregs CPA 149.3 m at 663 s"
duration_s: 910
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 10.605704, speed_mps: 5.73}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.73}
    - {north_m: 7091.058349, east_m: 1327.78612, speed_mps: 5.73}
vessels:
  - name: "CR_SO 1"
    length_m: 21.6
    width_m: 5.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1385.323336, east_m: -5499.699026, course_deg: 68.168342, speed_mps: 10.119919}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
