schema: pelorus.scenario/1
name: "ot_en_172"
description: "generated OT_en (seed 2002, index 172): OT_en colregs CPA 222.5 m at 929 s"
duration_s: 1170
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 107.749933, speed_mps: 6.32}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.32}
    - {north_m: -2864.006745, east_m: 8947.190437, speed_mps: 6.32}
vessels:
  - name: "OT_en 1"
    length_m: 16.4
    width_m: 4.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -5003.306236, east_m: -4439.945745, course_deg: 71.212381, speed_mps: 11.210188}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
