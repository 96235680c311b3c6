schema: pelorus.scenario/1
name: "cr_gw_079"
description: "generated CR_GW (seed 3003, index 79): CR_GW colregs CPA 52.8 m at 716 s"
duration_s: 960
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 232.656725, speed_mps: 6.67}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.67}
    - {north_m: -5097.288993, east_m: -6680.674753, speed_mps: 6.67}
vessels:
  - name: "CR_GW 1"
    length_m: 34.7
    width_m: 9.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2935.73593, east_m: -6623.180805, course_deg: 153.771281, speed_mps: 9.007775}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
