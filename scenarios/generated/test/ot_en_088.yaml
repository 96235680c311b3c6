schema: pelorus.scenario/1
name: "ot_en_088"
description: "generated OT_en (seed 2002, index 88): OT_en colregs CPA 84.3 m at 794 s"
duration_s: 1040
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 24.771195, speed_mps: 4.87}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.87}
    - {north_m: 6414.755295, east_m: 2960.120529, speed_mps: 4.87}
vessels:
  - name: "OT_en 1"
    length_m: 14.5
    width_m: 3.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2769.404798, east_m: 2405.255959, course_deg: 352.247531, speed_mps: 7.910333}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
