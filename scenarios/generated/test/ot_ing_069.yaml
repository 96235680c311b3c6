schema: pelorus.scenario/1
name: "ot_ing_069"
description: "generated OT_ing (seed 2002, index 69): OT_ing colregs CPA 57.8 m at 999 s"
duration_s: 1240
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 340.136149, speed_mps: 3.47}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.47}
    - {north_m: 5927.800357, east_m: -2141.604717, speed_mps: 3.47}
vessels:
  - name: "OT_ing 1"
    length_m: 7.8
    width_m: 1.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2076.323814, east_m: -1196.672951, course_deg: 358.40324, speed_mps: 1.158377}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
