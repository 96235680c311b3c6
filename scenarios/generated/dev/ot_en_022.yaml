schema: pelorus.scenario/1
name: "ot_en_022"
description: "generated OT_en (seed 1001, index 22): OT_en colregs CPA 194.2 m at 916 s"
duration_s: 1160
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 321.362442, speed_mps: 7.17}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.17}
    - {north_m: 8058.882019, east_m: -6441.974576, speed_mps: 7.17}
vessels:
  - name: "OT_en 1"
    length_m: 17.3
    width_m: 4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3792.429795, east_m: -1335.248099, course_deg: 341.808726, speed_mps: 10.319507}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
