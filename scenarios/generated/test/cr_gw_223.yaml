schema: pelorus.scenario/1
name: "cr_gw_223"
description: "generated CR_GW (seed 2002, index 223): CR_GW colregs CPA 109.5 m at 550 s"
duration_s: 800
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 179.10342, speed_mps: 7.08}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.08}
    - {north_m: -7663.061684, east_m: 119.923449, speed_mps: 7.08}
vessels:
  - name: "CR_GW 1"
    length_m: 26
    width_m: 7.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -6249.37856, east_m: -4166.513493, course_deg: 62.0475, speed_mps: 8.881352}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
