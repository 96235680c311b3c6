schema: pelorus.scenario/1
name: "cr_gw_069"
description: "generated CR_GW (seed 3003, index 69): CR_GW colregs CPA 76 m at 884 s"
duration_s: 1130
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 144.31834, speed_mps: 3.94}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.94}
    - {north_m: -5240.930223, east_m: 3763.447255, speed_mps: 3.94}
vessels:
  - name: "CR_GW 1"
    length_m: 33.9
    width_m: 8.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3752.661554, east_m: -689.914887, course_deg: 70.525616, speed_mps: 3.175399}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
