schema: pelorus.scenario/1
name: "ho_022"
description: "generated HO (seed 3003, index 22): HO colregs CPA 231.7 m at 391 s"
duration_s: 640
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 223.917975, speed_mps: 6.33}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.33}
    - {north_m: -4358.882327, east_m: -4197.280822, speed_mps: 6.33}
vessels:
  - name: "HO 1"
    length_m: 23.8
    width_m: 7.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4593.233949, east_m: -3988.934124, course_deg: 35.287087, speed_mps: 9.261257}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
