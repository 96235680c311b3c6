schema: pelorus.scenario/1
name: "cr_so_230"
description: "generated CR_SO (seed 2002, index 230): CR_SO colregs CPA 272.5 m at 884 s"
duration_s: 1130
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 243.54505, speed_mps: 4.95}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.95}
    - {north_m: -3382.858748, east_m: -6798.346045, speed_mps: 4.95}
vessels:
  - name: "CR_SO 1"
    length_m: 20.8
    width_m: 4.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4100.126162, east_m: -716.192442, course_deg: 302.114741, speed_mps: 4.637666}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
