schema: pelorus.scenario/1
name: "ho_288"
description: "generated HO (seed 2002, index 288): HO colregs CPA 125.7 m at 755 s"
duration_s: 1000
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 147.229877, speed_mps: 5.59}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.59}
    - {north_m: -6382.043624, east_m: 4108.237966, speed_mps: 5.59}
vessels:
  - name: "HO 1"
    length_m: 32
    width_m: 9.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -5343.773171, east_m: 4230.776613, course_deg: 310.001901, speed_mps: 3.531584}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
