schema: pelorus.scenario/1
name: "cr_gw_097"
description: "generated CR_GW (seed 2002, index 97): CR_GW colregs CPA 179.7 m at 508 s"
duration_s: 750
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 149.447974, speed_mps: 5.58}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.58}
    - {north_m: -5326.323764, east_m: 3143.962494, speed_mps: 5.58}
vessels:
  - name: "CR_GW 1"
    length_m: 28.4
    width_m: 10
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3204.94108, east_m: -2801.206038, course_deg: 81.651173, speed_mps: 8.702737}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
