schema: pelorus.scenario/1
name: "cr_gw_247"
description: "generated CR_GW (seed 3003, index 247): CR_GW colregs CPA 266.4 m at 330 s"
duration_s: 580
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 183.075222, speed_mps: 5.69}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.69}
    - {north_m: -5292.567521, east_m: -284.339722, speed_mps: 5.69}
vessels:
  - name: "CR_GW 1"
    length_m: 28.9
    width_m: 9.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2772.898322, east_m: -1815.746372, course_deg: 69.186289, speed_mps: 6.232496}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
