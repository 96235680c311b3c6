schema: pelorus.scenario/1
name: "ot_ing_015"
description: "generated OT_ing (seed 2002, index 15): OT_ing colregs CPA 73.2 m at 1035 s"
duration_s: 1280
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 113.386168, speed_mps: 6.25}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.25}
    - {north_m: -3969.263178, east_m: 9178.504771, speed_mps: 6.25}
vessels:
  - name: "OT_ing 1"
    length_m: 15.4
    width_m: 4.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -557.806883, east_m: 2681.352878, course_deg: 120.640922, speed_mps: 3.674895}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
