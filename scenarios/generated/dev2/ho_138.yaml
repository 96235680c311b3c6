schema: pelorus.scenario/1
name: "ho_138"
description: "generated HO (seed 3003, index 138): HO colregs CPA 185.7 m at 368 s"
duration_s: 610
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 333.359728, speed_mps: 7.98}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.98}
    - {north_m: 6138.709504, east_m: -3079.435414, speed_mps: 7.98}
vessels:
  - name: "HO 1"
    length_m: 19
    width_m: 5.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3583.320983, east_m: -2154.24499, course_deg: 147.228895, speed_mps: 3.393564}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
