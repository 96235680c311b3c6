schema: pelorus.scenario/1
name: "ho_296"
description: "generated HO (seed 3003, index 296): HO colregs CPA 35.5 m at 510 s"
duration_s: 760
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 248.891284, speed_mps: 5.22}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.22}
    - {north_m: -2149.019788, east_m: -5566.793493, speed_mps: 5.22}
vessels:
  - name: "HO 1"
    length_m: 38.6
    width_m: 9.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2115.430603, east_m: -6491.573888, course_deg: 74.392381, speed_mps: 8.173539}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
