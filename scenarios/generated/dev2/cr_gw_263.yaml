schema: pelorus.scenario/1
name: "cr_gw_263"
description: "generated CR_GW (seed 3003, index 263): CR_GW colregs CPA 2.1 m at 649 s"
duration_s: 890
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 276.124757, speed_mps: 5.41}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.41}
    - {north_m: 727.106916, east_m: -6776.000114, speed_mps: 5.41}
vessels:
  - name: "CR_GW 1"
    length_m: 20.5
    width_m: 6.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 5842.871604, east_m: -3243.100125, course_deg: 182.625581, speed_mps: 8.433593}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
