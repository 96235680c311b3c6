schema: pelorus.scenario/1
name: "cr_so_008"
description: "generated CR_SO (seed 2002, index 8): CR_SO colregs CPA 148 m at 495 s"
duration_s: 740
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 163.888026, speed_mps: 6.91}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.91}
    - {north_m: -6833.99404, east_m: 1974.078271, speed_mps: 6.91}
vessels:
  - name: "CR_SO 1"
    length_m: 32.4
    width_m: 7.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2435.380772, east_m: 3574.631999, course_deg: 253.916717, speed_mps: 5.335253}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
