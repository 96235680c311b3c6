schema: pelorus.scenario/1
name: "ot_ing_027"
description: "generated OT_ing (seed 1001, index 27): OT_ing colregs CPA 67.3 m at 839 s"
duration_s: 1080
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 107.755488, speed_mps: 7.7}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.7}
    - {north_m: -3145.921159, east_m: 9824.613787, speed_mps: 7.7}
vessels:
  - name: "OT_ing 1"
    length_m: 32.8
    width_m: 7.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1449.541608, east_m: 3855.63585, course_deg: 101.156821, speed_mps: 2.820029}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
