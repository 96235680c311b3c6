schema: pelorus.scenario/1
name: "cr_gw_079"
description: "generated CR_GW (seed 2002, index 79): CR_GW colregs CPA 39.6 m at 438 s"
duration_s: 680
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 233.254324, speed_mps: 4.84}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.84}
    - {north_m: -3165.535166, east_m: -4239.833081, speed_mps: 4.84}
vessels:
  - name: "CR_GW 1"
    length_m: 18.4
    width_m: 6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -389.983923, east_m: -5243.28057, course_deg: 104.48047, speed_mps: 8.376613}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
