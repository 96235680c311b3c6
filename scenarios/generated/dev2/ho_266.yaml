schema: pelorus.scenario/1
name: "ho_266"
description: "generated HO (seed 3003, index 266): HO colregs CPA 42 m at 442 s"
duration_s: 690
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 255.833008, speed_mps: 5.12}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.12}
    - {north_m: -1354.14642, east_m: -5364.528247, speed_mps: 5.12}
vessels:
  - name: "HO 1"
    length_m: 30.2
    width_m: 7.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -196.848107, east_m: -4143.107295, course_deg: 101.542386, speed_mps: 4.51063}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
