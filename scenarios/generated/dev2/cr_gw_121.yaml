schema: pelorus.scenario/1
name: "cr_gw_121"
description: "generated CR_GW (seed 3003, index 121): CR_GW colregs CPA 157.7 m at 708 s"
duration_s: 950
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 337.345333, speed_mps: 7.99}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.99}
    - {north_m: 8850.527051, east_m: -3694.030478, speed_mps: 7.99}
vessels:
  - name: "CR_GW 1"
    length_m: 17
    width_m: 4.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 6952.948717, east_m: 2053.812376, course_deg: 246.491263, speed_mps: 6.28569}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
