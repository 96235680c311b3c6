schema: pelorus.scenario/1
name: "cr_gw_247"
description: "generated CR_GW (seed 2002, index 247): CR_GW colregs CPA 155.6 m at 635 s"
duration_s: 880
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 4.065813, speed_mps: 7.79}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.79}
    - {north_m: 8832.913814, east_m: 627.85396, speed_mps: 7.79}
vessels:
  - name: "CR_GW 1"
    length_m: 13.6
    width_m: 3.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4020.599725, east_m: 2332.466465, course_deg: 294.447167, speed_mps: 3.192055}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
