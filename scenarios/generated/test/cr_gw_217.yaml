schema: pelorus.scenario/1
name: "cr_gw_217"
description: "generated CR_GW (seed 2002, index 217): CR_GW colregs CPA 160.9 m at 666 s"
duration_s: 910
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 273.400173, speed_mps: 3.77}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.77}
    - {north_m: 322.091529, east_m: -5421.140059, speed_mps: 3.77}
vessels:
  - name: "CR_GW 1"
    length_m: 36.3
    width_m: 9.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3620.371661, east_m: -2111.96063, course_deg: 184.343869, speed_mps: 5.100663}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
