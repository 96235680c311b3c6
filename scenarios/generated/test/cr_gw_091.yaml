schema: pelorus.scenario/1
name: "cr_gw_091"
description: "generated CR_GW (seed 2002, index 91): CR_GW colregs CPA 153 m at 430 s"
duration_s: 680
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 283.695686, speed_mps: 3.73}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.73}
    - {north_m: 1074.060748, east_m: -4407.416303, speed_mps: 3.73}
vessels:
  - name: "CR_GW 1"
    length_m: 7.8
    width_m: 2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1518.73552, east_m: -1347.258714, course_deg: 195.154105, speed_mps: 2.965709}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
