schema: pelorus.scenario/1
name: "cr_gw_225"
description: "generated CR_GW (seed 3003, index 225): CR_GW colregs CPA 144.7 m at 787 s"
duration_s: 1030
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 163.250728, speed_mps: 6.45}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.45}
    - {north_m: -8276.799718, east_m: 2490.919244, speed_mps: 6.45}
vessels:
  - name: "CR_GW 1"
    length_m: 35.5
    width_m: 10.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2037.199945, east_m: -1373.715559, course_deg: 134.608098, speed_mps: 5.267932}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
