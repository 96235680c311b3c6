schema: pelorus.scenario/1
name: "cr_gw_115"
description: "generated CR_GW (seed 3003, index 115): CR_GW colregs CPA 233 m at 812 s"
duration_s: 1060
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 169.831074, speed_mps: 5.7}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.7}
    - {north_m: -7915.672268, east_m: 1419.822718, speed_mps: 5.7}
vessels:
  - name: "CR_GW 1"
    length_m: 28.7
    width_m: 8.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -85.762476, east_m: -2757.044859, course_deg: 142.867286, speed_mps: 7.264251}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
