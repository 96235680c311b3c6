schema: pelorus.scenario/1
name: "cr_gw_071"
description: "generated CR_GW (seed 3003, index 71): CR_GW colregs CPA 48 m at 509 s"
duration_s: 750
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 330.042578, speed_mps: 7.08}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.08}
    - {north_m: 6333.360054, east_m: -3650.294567, speed_mps: 7.08}
vessels:
  - name: "CR_GW 1"
    length_m: 20.8
    width_m: 4.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1331.36768, east_m: 3621.059085, course_deg: 288.670181, speed_mps: 11.271644}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
