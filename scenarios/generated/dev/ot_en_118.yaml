schema: pelorus.scenario/1
name: "ot_en_118"
description: "generated OT_en (seed 1001, index 118): OT_en colregs CPA 186 m at 590 s"
duration_s: 830
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 188.723131, speed_mps: 4.56}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.56}
    - {north_m: -5717.885717, east_m: -877.322045, speed_mps: 4.56}
vessels:
  - name: "OT_en 1"
    length_m: 14.6
    width_m: 5.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3560.3962, east_m: 173.800324, course_deg: 183.640832, speed_mps: 10.565608}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
