schema: pelorus.scenario/1
name: "cr_so_110"
description: "generated CR_SO (seed 1001, index 110): CR_SO colregs CPA 183.2 m at 505 s"
duration_s: 750
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 330.421181, speed_mps: 6.06}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.06}
    - {north_m: 5692.03906, east_m: -3230.745477, speed_mps: 6.06}
vessels:
  - name: "CR_SO 1"
    length_m: 32.6
    width_m: 8.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1844.076521, east_m: -5132.105353, course_deg: 74.898777, speed_mps: 7.540709}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
