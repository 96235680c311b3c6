schema: pelorus.scenario/1
name: "ot_ing_069"
description: "generated OT_ing (seed 1001, index 69): OT_ing colregs CPA 235.9 m at 1042 s"
duration_s: 1290
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 59.0811, speed_mps: 7.72}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.72}
    - {north_m: 6144.721632, east_m: 10259.400251, speed_mps: 7.72}
vessels:
  - name: "OT_ing 1"
    length_m: 25.6
    width_m: 6.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3104.179243, east_m: 1897.49553, course_deg: 79.987383, speed_mps: 5.080252}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
