schema: pelorus.scenario/1
name: "ot_en_094"
description: "generated OT_en (seed 2002, index 94): OT_en colregs CPA 229.8 m at 1175 s"
duration_s: 1420
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 170.212025, speed_mps: 6.95}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.95}
    - {north_m: -11696.23007, east_m: 2017.761919, speed_mps: 6.95}
vessels:
  - name: "OT_en 1"
    length_m: 25.9
    width_m: 5.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2998.624303, east_m: -741.174003, course_deg: 167.924189, speed_mps: 9.551657}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
