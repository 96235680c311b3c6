schema: pelorus.scenario/1
name: "cr_so_086"
description: "generated CR_SO (seed 2002, index 86): CR_SO colregs CPA 115.1 m at 777 s"
duration_s: 1020
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 233.205779, speed_mps: 4.01}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.01}
    - {north_m: -3647.681637, east_m: -4876.982132, speed_mps: 4.01}
vessels:
  - name: "CR_SO 1"
    length_m: 10.2
    width_m: 2.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -5368.427941, east_m: 879.855406, course_deg: 317.18153, speed_mps: 6.175093}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
