schema: pelorus.scenario/1
name: "cr_gw_243"
description: "generated CR_GW (seed 3003, index 243): CR_GW colregs CPA 203.2 m at 636 s"
duration_s: 880
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 235.802164, speed_mps: 5.62}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.62}
    - {north_m: -3903.789382, east_m: -5744.718254, speed_mps: 5.62}
vessels:
  - name: "CR_GW 1"
    length_m: 9.6
    width_m: 3.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 321.426595, east_m: -2835.236441, course_deg: 183.570121, speed_mps: 3.986003}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
