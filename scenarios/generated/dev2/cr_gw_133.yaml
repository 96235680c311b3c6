schema: pelorus.scenario/1
name: "cr_gw_133"
description: "generated CR_GW (seed 3003, index 133): CR_GW colregs CPA 0.6 m at 352 s"
duration_s: 600
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 197.543944, speed_mps: 5.6}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.6}
    - {north_m: -5110.685177, east_m: -1615.703261, speed_mps: 5.6}
vessels:
  - name: "CR_GW 1"
    length_m: 7.9
    width_m: 2.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1684.747527, east_m: -3681.224398, course_deg: 93.614012, speed_mps: 8.782606}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
