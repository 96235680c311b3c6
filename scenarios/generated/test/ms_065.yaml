schema: pelorus.scenario/1
name: "ms_065"
description: "generated MS (seed 2002, index 65): OT_en colregs CPA 232 m at 1080 s; OT_en colregs CPA 148.6 m at 1494 s"
duration_s: 1740
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 307.520906, speed_mps: 4.73}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.73}
    - {north_m: 6230.712175, east_m: -8113.890426, speed_mps: 4.73}
vessels:
  - name: "OT_en 1"
    length_m: 11.5
    width_m: 3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1723.276421, east_m: 3408.133102, course_deg: 304.437782, speed_mps: 8.244255}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "OT_en 2"
    length_m: 35.9
    width_m: 7.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1151.84765, east_m: 4727.539328, course_deg: 298.543666, speed_mps: 7.843638}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
