schema: pelorus.scenario/1
name: "cr_so_200"
description: "generated CR_SO (seed 2002, index 200): CR_SO colregs CPA 223.9 m at 844 s"
duration_s: 1090
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 156.881943, speed_mps: 4.35}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.35}
    - {north_m: -6200.142756, east_m: 2646.894794, speed_mps: 4.35}
vessels:
  - name: "CR_SO 1"
    length_m: 19.6
    width_m: 5.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2498.252248, east_m: 4662.187376, course_deg: 251.962669, speed_mps: 4.133759}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
