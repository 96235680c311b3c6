schema: pelorus.scenario/1
name: "cr_gw_189"
description: "generated CR_GW (seed 3003, index 189): CR_GW colregs CPA 163.5 m at 852 s"
duration_s: 1100
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 31.125223, speed_mps: 4.16}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.16}
    - {north_m: 5629.316478, east_m: 3399.20167, speed_mps: 4.16}
vessels:
  - name: "CR_GW 1"
    length_m: 29.9
    width_m: 7.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1972.204362, east_m: 3315.104354, course_deg: 344.829344, speed_mps: 6.255486}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
