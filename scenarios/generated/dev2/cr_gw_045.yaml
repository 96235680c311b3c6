schema: pelorus.scenario/1
name: "cr_gw_045"
description: "generated CR_GW (seed 3003, index 45): CR_GW colregs CPA 158.3 m at 571 s"
duration_s: 820
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 63.797852, speed_mps: 5.09}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.09}
    - {north_m: 2725.976536, east_m: 5539.391516, speed_mps: 5.09}
vessels:
  - name: "CR_GW 1"
    length_m: 24.4
    width_m: 6.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1115.906372, east_m: 3156.519276, course_deg: 345.239285, speed_mps: 4.06938}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
