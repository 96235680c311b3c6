schema: pelorus.scenario/1
name: "cr_so_176"
description: "generated CR_SO (seed 2002, index 176): CR_SO colregs CPA 55.3 m at 709 s"
duration_s: 950
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 109.619631, speed_mps: 4.05}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.05}
    - {north_m: -1963.440391, east_m: 5508.00854, speed_mps: 4.05}
vessels:
  - name: "CR_SO 1"
    length_m: 31.9
    width_m: 9.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1188.969855, east_m: 5875.227381, course_deg: 236.567745, speed_mps: 5.371738}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
