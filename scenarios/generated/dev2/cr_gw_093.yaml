schema: pelorus.scenario/1
name: "cr_gw_093"
description: "generated CR_GW (seed 3003, index 93): CR_GW colregs CPA 3.4 m at 440 s"
duration_s: 680
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 55.318587, speed_mps: 5.16}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.16}
    - {north_m: 3134.577609, east_m: 4530.044222, speed_mps: 5.16}
vessels:
  - name: "CR_GW 1"
    length_m: 29.7
    width_m: 8.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 672.582425, east_m: 2204.100327, course_deg: 331.324326, speed_mps: 1.61112}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
