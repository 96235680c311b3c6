schema: pelorus.scenario/1
name: "cr_gw_163"
description: "generated CR_GW (seed 2002, index 163): CR_GW colregs CPA 38.9 m at 783 s"
duration_s: 1030
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 100.877778, speed_mps: 5.99}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.99}
    - {north_m: -1541.741561, east_m: 8022.906646, speed_mps: 5.99}
vessels:
  - name: "CR_GW 1"
    length_m: 34.8
    width_m: 11.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2447.255307, east_m: 1000.240023, course_deg: 66.587601, speed_mps: 4.968825}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
