schema: pelorus.scenario/1
name: "cr_so_164"
description: "generated CR_SO (seed 2002, index 164): CR_SO colregs CPA 144.1 m at 809 s"
duration_s: 1050
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 99.273851, speed_mps: 4.35}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.35}
    - {north_m: -1058.37507, east_m: 6481.65862, speed_mps: 4.35}
vessels:
  - name: "CR_SO 1"
    length_m: 15.9
    width_m: 5.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2572.001248, east_m: 5913.157755, course_deg: 216.071336, speed_mps: 5.003145}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
