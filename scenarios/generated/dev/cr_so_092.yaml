schema: pelorus.scenario/1
name: "cr_so_092"
description: "generated CR_SO (seed 1001, index 92): CR_SO colregs CPA 253.8 m at 525 s"
duration_s: 770
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 326.583556, speed_mps: 6.09}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.09}
    - {north_m: 5583.490739, east_m: -3683.93345, speed_mps: 6.09}
vessels:
  - name: "CR_SO 1"
    length_m: 35.8
    width_m: 11.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3026.578927, east_m: -3665.225673, course_deg: 94.323566, speed_mps: 3.930524}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
