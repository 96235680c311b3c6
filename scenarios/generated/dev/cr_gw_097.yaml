schema: pelorus.scenario/1
name: "cr_gw_097"
description: "generated CR_GW (seed 1001, index 97): CR_GW colregs CPA 197 m at 802 s"
duration_s: 1050
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 101.309154, speed_mps: 5.78}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.78}
    - {north_m: -1582.353657, east_m: 7912.326959, speed_mps: 5.78}
vessels:
  - name: "CR_GW 1"
    length_m: 18.7
    width_m: 3.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -6124.412294, east_m: -1405.819151, course_deg: 47.631269, speed_mps: 9.717095}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
