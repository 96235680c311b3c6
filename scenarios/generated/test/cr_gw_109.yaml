schema: pelorus.scenario/1
name: "cr_gw_109"
description: "generated CR_GW (seed 2002, index 109): CR_GW colregs CPA 113.9 m at 367 s"
duration_s: 610
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 7.304872, speed_mps: 6.09}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.09}
    - {north_m: 5668.515776, east_m: 726.643591, speed_mps: 6.09}
vessels:
  - name: "CR_GW 1"
    length_m: 32.8
    width_m: 10.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2219.613543, east_m: 1905.877075, course_deg: 272.544033, speed_mps: 4.648526}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
