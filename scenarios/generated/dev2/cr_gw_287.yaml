schema: pelorus.scenario/1
name: "cr_gw_287"
description: "generated CR_GW (seed 3003, index 287): CR_GW colregs CPA 271.1 m at 834 s"
duration_s: 1080
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 302.967298, speed_mps: 7.59}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.59}
    - {north_m: 5548.911134, east_m: -8555.259965, speed_mps: 7.59}
vessels:
  - name: "CR_GW 1"
    length_m: 36.7
    width_m: 10.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4323.794853, east_m: 3480.798433, course_deg: 265.564716, speed_mps: 10.815097}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
