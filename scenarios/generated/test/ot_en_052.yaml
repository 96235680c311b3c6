schema: pelorus.scenario/1
name: "ot_en_052"
description: "generated OT_en (seed 2002, index 52): OT_en colregs CPA 237.6 m at 730 s"
duration_s: 970
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 106.704253, speed_mps: 4.65}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.65}
    - {north_m: -1871.323543, east_m: 6235.764464, speed_mps: 4.65}
vessels:
  - name: "OT_en 1"
    length_m: 15.2
    width_m: 3.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1154.711358, east_m: -2162.066769, course_deg: 113.789365, speed_mps: 7.907557}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
