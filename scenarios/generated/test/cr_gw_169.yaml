schema: pelorus.scenario/1
name: "cr_gw_169"
description: "generated CR_GW (seed 2002, index 169): CR_GW colregs CPA 91.6 m at 749 s"
duration_s: 990
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 274.828654, speed_mps: 3.28}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.28}
    - {north_m: 441.689243, east_m: -5228.577096, speed_mps: 3.28}
vessels:
  - name: "CR_GW 1"
    length_m: 31.9
    width_m: 6.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3650.721622, east_m: -1471.931684, course_deg: 196.987807, speed_mps: 4.852474}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
