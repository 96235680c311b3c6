schema: pelorus.scenario/1
name: "ot_en_250"
description: "generated OT_en (seed 2002, index 250): OT_en colregs CPA 262.1 m at 1429 s"
duration_s: 1670
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 326.421768, speed_mps: 6.76}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.76}
    - {north_m: 11071.650113, east_m: -7349.925197, speed_mps: 6.76}
vessels:
  - name: "OT_en 1"
    length_m: 14.5
    width_m: 3.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4231.661116, east_m: 2992.602968, course_deg: 326.843457, speed_mps: 10.381737}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
