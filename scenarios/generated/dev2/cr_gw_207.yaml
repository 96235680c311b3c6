schema: pelorus.scenario/1
name: "cr_gw_207"
description: "generated CR_GW (seed 3003, index 207): CR_GW colregs CPA 103.6 m at 745 s"
duration_s: 990
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 242.954127, speed_mps: 6.58}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.58}
    - {north_m: -3871.438458, east_m: -7583.110569, speed_mps: 6.58}
vessels:
  - name: "CR_GW 1"
    length_m: 32.9
    width_m: 7.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3259.046077, east_m: -3925.590883, course_deg: 183.97973, speed_mps: 7.274939}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
