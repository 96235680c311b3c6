schema: pelorus.scenario/1
name: "ot_en_058"
description: "generated OT_en (seed 2002, index 58): OT_en colregs CPA 229.5 m at 692 s"
duration_s: 940
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 179.690111, speed_mps: 5.55}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.55}
    - {north_m: -7216.894441, east_m: 39.033604, speed_mps: 5.55}
vessels:
  - name: "OT_en 1"
    length_m: 38.1
    width_m: 13.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2662.158767, east_m: -1077.225767, course_deg: 168.489391, speed_mps: 9.438838}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
