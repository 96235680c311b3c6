schema: pelorus.scenario/1
name: "cr_so_062"
description: "generated CR_SO (seed 1001, index 62): CR_SO colregs CPA 108.4 m at 423 s"
duration_s: 670
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 96.478633, speed_mps: 6.42}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.42}
    - {north_m: -711.003827, east_m: 6261.159279, speed_mps: 6.42}
vessels:
  - name: "CR_SO 1"
    length_m: 7.6
    width_m: 2.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4278.578654, east_m: 1697.380134, course_deg: 168.762901, speed_mps: 10.943625}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
