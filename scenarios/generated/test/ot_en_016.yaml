schema: pelorus.scenario/1
name: "ot_en_016"
description: "generated OT_en (seed 2002, index 16): OT_en colregs CPA 163.9 m at 506 s"
duration_s: 750
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 236.732063, speed_mps: 5.42}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.42}
    - {north_m: -3326.986165, east_m: -5071.03422, speed_mps: 5.42}
vessels:
  - name: "OT_en 1"
    length_m: 7.6
    width_m: 1.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3284.982743, east_m: 503.505531, course_deg: 208.710685, speed_mps: 10.835275}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
