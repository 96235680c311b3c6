schema: pelorus.scenario/1
name: "ot_en_214"
description: "generated OT_en (seed 2002, index 214): OT_en colregs CPA 75.9 m at 1239 s"
duration_s: 1480
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 17.891919, speed_mps: 3.69}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.69}
    - {north_m: 7100.359541, east_m: 2292.247767, speed_mps: 3.69}
vessels:
  - name: "OT_en 1"
    length_m: 21.1
    width_m: 6.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -5028.164322, east_m: -2457.995395, course_deg: 22.810349, speed_mps: 8.180738}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
