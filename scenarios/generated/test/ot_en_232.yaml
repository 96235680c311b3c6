schema: pelorus.scenario/1
name: "ot_en_232"
description: "generated OT_en (seed 2002, index 232): OT_en colregs CPA 68.6 m at 681 s"
duration_s: 930
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 353.400498, speed_mps: 4.93}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.93}
    - {north_m: 6541.266896, east_m: -756.792839, speed_mps: 4.93}
vessels:
  - name: "OT_en 1"
    length_m: 34.1
    width_m: 7.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2195.475375, east_m: -816.763732, course_deg: 3.774415, speed_mps: 8.173257}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
