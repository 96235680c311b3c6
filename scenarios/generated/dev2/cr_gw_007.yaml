schema: pelorus.scenario/1
name: "cr_gw_007"
description: "generated CR_GW (seed 3003, index 7): CR_GW colregs CPA 249.5 m at 352 s"
duration_s: 600
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 205.247967, speed_mps: 7.65}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.65}
    - {north_m: -5960.459136, east_m: -2810.876534, speed_mps: 7.65}
vessels:
  - name: "CR_GW 1"
    length_m: 35.5
    width_m: 10
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2067.511791, east_m: -3234.244356, course_deg: 104.945627, speed_mps: 6.478505}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
