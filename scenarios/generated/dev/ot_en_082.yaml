schema: pelorus.scenario/1
name: "ot_en_082"
description: "generated OT_en (seed 1001, index 82): OT_en colregs CPA 260.8 m at 786 s"
duration_s: 1030
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 318.662557, speed_mps: 3.46}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.46}
    - {north_m: 4177.482721, east_m: -3674.8481, speed_mps: 3.46}
vessels:
  - name: "OT_en 1"
    length_m: 13.4
    width_m: 3.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -901.657369, east_m: 2700.638663, course_deg: 305.925408, speed_mps: 6.900845}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
