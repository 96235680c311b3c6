schema: pelorus.scenario/1
name: "ho_240"
description: "generated HO (seed 2002, index 240): HO colregs CPA 89.2 m at 371 s"
duration_s: 620
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 210.408129, speed_mps: 7.24}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.24}
    - {north_m: -5596.212785, east_m: -3284.345887, speed_mps: 7.24}
vessels:
  - name: "HO 1"
    length_m: 19.8
    width_m: 5.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3490.04455, east_m: -2795.383382, course_deg: 48.054596, speed_mps: 4.938234}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
