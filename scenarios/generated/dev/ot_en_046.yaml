schema: pelorus.scenario/1
name: "ot_en_046"
description: "generated OT_en (seed 1001, index 46): OT_en colregs CPA 182.5 m at 625 s"
duration_s: 870
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 203.227532, speed_mps: 7.45}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.45}
    - {north_m: -7794.039927, east_m: -3344.963955, speed_mps: 7.45}
vessels:
  - name: "OT_en 1"
    length_m: 39.3
    width_m: 8.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 270.341672, east_m: 3431.241183, course_deg: 227.959666, speed_mps: 11.302351}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
