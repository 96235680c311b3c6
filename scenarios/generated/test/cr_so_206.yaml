schema: pelorus.scenario/1
name: "cr_so_206"
description: "generated CR_SO (seed 2002, index 206): CR_SO colregs CPA 241.9 m at 586 s"
duration_s: 830
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 100.855228, speed_mps: 7.42}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.42}
    - {north_m: -1536.493303, east_m: 8012.611453, speed_mps: 7.42}
vessels:
  - name: "CR_SO 1"
    length_m: 9.7
    width_m: 3.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2943.851426, east_m: 4945.767279, course_deg: 192.577531, speed_mps: 6.208564}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
