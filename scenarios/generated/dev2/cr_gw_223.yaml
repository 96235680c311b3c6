schema: pelorus.scenario/1
name: "cr_gw_223"
description: "generated CR_GW (seed 3003, index 223): CR_GW colregs CPA 216.8 m at 510 s"
duration_s: 750
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 234.994823, speed_mps: 3.65}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.65}
    - {north_m: -2717.669017, east_m: -3880.487258, speed_mps: 3.65}
vessels:
  - name: "CR_GW 1"
    length_m: 24.2
    width_m: 5.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1399.310425, east_m: -2177.758552, course_deg: 168.799529, speed_mps: 5.278076}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
