schema: pelorus.scenario/1
name: "ot_ing_249"
description: "generated OT_ing (seed 2002, index 249): OT_ing colregs CPA 202 m at 641 s"
duration_s: 890
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 153.531388, speed_mps: 4.57}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.57}
    - {north_m: -5431.31751, east_m: 2704.241001, speed_mps: 4.57}
vessels:
  - name: "OT_ing 1"
    length_m: 34.7
    width_m: 7.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1606.354259, east_m: 1241.133742, course_deg: 184.056647, speed_mps: 1.806479}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
