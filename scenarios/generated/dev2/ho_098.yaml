schema: pelorus.scenario/1
name: "ho_098"
description: "generated HO (seed 3003, index 98): HO colregs CPA 19.6 m at 670 s"
duration_s: 910
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 199.918103, speed_mps: 3.91}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.91}
    - {north_m: -5225.617417, east_m: -1893.514781, speed_mps: 3.91}
vessels:
  - name: "HO 1"
    length_m: 18.9
    width_m: 4.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -5150.918954, east_m: -2709.698936, course_deg: 34.402757, speed_mps: 4.848277}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
