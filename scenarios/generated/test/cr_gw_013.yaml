schema: pelorus.scenario/1
name: "cr_gw_013"
description: "generated CR_GW (seed 2002, index 13): CR_GW colregs CPA 168 m at 651 s"
duration_s: 900
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 61.077534, speed_mps: 4.93}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.93}
    - {north_m: 3113.098075, east_m: 5634.144955, speed_mps: 4.93}
vessels:
  - name: "CR_GW 1"
    length_m: 32.2
    width_m: 9.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1540.590823, east_m: 5704.03194, course_deg: 318.832669, speed_mps: 6.637925}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
