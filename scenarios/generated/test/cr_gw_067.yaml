schema: pelorus.scenario/1
name: "cr_gw_067"
description: "generated CR_GW (seed 2002, index 67): CR_GW colregs CPA 158 m at 787 s"
duration_s: 1030
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 307.986303, speed_mps: 7.37}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.37}
    - {north_m: 5903.063875, east_m: -7559.301297, speed_mps: 7.37}
vessels:
  - name: "CR_GW 1"
    length_m: 23.7
    width_m: 7.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1914.327456, east_m: 1032.141495, course_deg: 286.871287, speed_mps: 7.617828}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
