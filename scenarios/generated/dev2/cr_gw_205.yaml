schema: pelorus.scenario/1
name: "cr_gw_205"
description: "generated CR_GW (seed 3003, index 205): CR_GW colregs CPA 49.6 m at 457 s"
duration_s: 700
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 316.709009, speed_mps: 6.19}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.19}
    - {north_m: 4609.667763, east_m: -4342.562851, speed_mps: 6.19}
vessels:
  - name: "CR_GW 1"
    length_m: 15.2
    width_m: 5.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2935.221922, east_m: -915.179853, course_deg: 228.56656, speed_mps: 2.851196}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
