schema: pelorus.scenario/1
name: "cr_so_092"
description: "generated CR_SO (seed 2002, index 92): CR_SO colregs CPA 81.1 m at 621 s"
duration_s: 870
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 186.296108, speed_mps: 3.8}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.8}
    - {north_m: -5273.996369, east_m: -581.892001, speed_mps: 3.8}
vessels:
  - name: "CR_SO 1"
    length_m: 36
    width_m: 8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3011.239292, east_m: 549.449065, course_deg: 313.005771, speed_mps: 1.603608}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
