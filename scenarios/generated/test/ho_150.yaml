schema: pelorus.scenario/1
name: "ho_150"
description: "generated HO (seed 2002, index 150): HO colregs CPA 101.1 m at 534 s"
duration_s: 780
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 97.633572, speed_mps: 6.19}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.19}
    - {north_m: -907.038715, east_m: 6767.687641, speed_mps: 6.19}
vessels:
  - name: "HO 1"
    length_m: 8.1
    width_m: 1.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 168.588238, east_m: 5453.553431, course_deg: 256.907831, speed_mps: 4.188087}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
