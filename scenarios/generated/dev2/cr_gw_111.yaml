schema: pelorus.scenario/1
name: "cr_gw_111"
description: "generated CR_GW (seed 3003, index 111): CR_GW colregs CPA 16 m at 544 s"
duration_s: 790
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 252.696112, speed_mps: 4.88}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.88}
    - {north_m: -1741.568707, east_m: -5590.197266, speed_mps: 4.88}
vessels:
  - name: "CR_GW 1"
    length_m: 16.5
    width_m: 4.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 236.607482, east_m: -3836.800745, course_deg: 127.819418, speed_mps: 3.028324}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
