schema: pelorus.scenario/1
name: "ho_264"
description: "generated HO (seed 2002, index 264): HO colregs CPA 75.2 m at 629 s"
duration_s: 870
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 2.581594, speed_mps: 4.49}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.49}
    - {north_m: 5900.305644, east_m: 266.031942, speed_mps: 4.49}
vessels:
  - name: "HO 1"
    length_m: 37.2
    width_m: 10.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4705.49989, east_m: 1317.448595, course_deg: 210.398556, speed_mps: 3.513617}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
