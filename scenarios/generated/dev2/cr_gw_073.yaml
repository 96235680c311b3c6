schema: pelorus.scenario/1
name: "cr_gw_073"
description: "generated CR_GW (seed 3003, index 73): CR_GW colregs CPA 201.9 m at 441 s"
duration_s: 690
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 260.10953, speed_mps: 4.81}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.81}
    - {north_m: -913.602188, east_m: -5239.850022, speed_mps: 4.81}
vessels:
  - name: "CR_GW 1"
    length_m: 29.9
    width_m: 8.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1560.031282, east_m: -3685.245605, course_deg: 144.379233, speed_mps: 5.878054}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
