schema: pelorus.scenario/1
name: "cr_gw_001"
description: "generated CR_GW (seed 1001, index 1): CR_GW colregs CPA 86.7 m at 699 s"
duration_s: 940
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 221.455018, speed_mps: 5.94}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.94}
    - {north_m: -5683.723956, east_m: -5020.584722, speed_mps: 5.94}
vessels:
  - name: "CR_GW 1"
    length_m: 37.5
    width_m: 9.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1863.862911, east_m: -7253.196656, course_deg: 138.480095, speed_mps: 9.66554}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
