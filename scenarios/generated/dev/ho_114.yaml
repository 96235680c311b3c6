schema: pelorus.scenario/1
name: "ho_114"
description: "generated HO (seed 1001, index 114): HO colregs CPA 251.2 m at 863 s"
duration_s: 1110
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 247.820268, speed_mps: 4.08}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.08}
    - {north_m: -2464.708468, east_m: -6045.696123, speed_mps: 4.08}
vessels:
  - name: "HO 1"
    length_m: 33.9
    width_m: 7.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1300.677542, east_m: -5720.031353, course_deg: 84.89588, speed_mps: 2.784273}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
