schema: pelorus.scenario/1
name: "cr_gw_151"
description: "generated CR_GW (seed 3003, index 151): CR_GW colregs CPA 135.2 m at 561 s"
duration_s: 810
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 120.307138, speed_mps: 7.8}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.8}
    - {north_m: -4197.555392, east_m: 7181.201343, speed_mps: 7.8}
vessels:
  - name: "CR_GW 1"
    length_m: 13.5
    width_m: 4.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4904.883514, east_m: 916.624585, course_deg: 45.676703, speed_mps: 6.800857}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
