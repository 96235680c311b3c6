schema: pelorus.scenario/1
name: "cr_so_140"
description: "generated CR_SO (seed 2002, index 140): CR_SO colregs CPA 239.3 m at 670 s"
duration_s: 910
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 354.964063, speed_mps: 7.8}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.8}
    - {north_m: 9062.880228, east_m: -798.627555, speed_mps: 7.8}
vessels:
  - name: "CR_SO 1"
    length_m: 12.4
    width_m: 3.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 5322.464071, east_m: -2807.880682, course_deg: 95.902528, speed_mps: 3.201377}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
