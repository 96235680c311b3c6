schema: pelorus.scenario/1
name: "cr_gw_239"
description: "generated CR_GW (seed 3003, index 239): CR_GW colregs CPA 236.7 m at 789 s"
duration_s: 1030
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 184.423848, speed_mps: 4.32}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.32}
    - {north_m: -6430.384925, east_m: -497.483538, speed_mps: 4.32}
vessels:
  - name: "CR_GW 1"
    length_m: 26.5
    width_m: 6.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4880.112974, east_m: -6221.774927, course_deg: 74.009475, speed_mps: 7.65799}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
