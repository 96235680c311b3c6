schema: pelorus.scenario/1
name: "cr_gw_217"
description: "generated CR_GW (seed 3003, index 217): CR_GW colregs CPA 249.8 m at 351 s"
duration_s: 600
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 28.987361, speed_mps: 7.96}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.96}
    - {north_m: 5927.147624, east_m: 3283.762635, speed_mps: 7.96}
vessels:
  - name: "CR_GW 1"
    length_m: 13.4
    width_m: 3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1070.141103, east_m: 2137.547403, course_deg: 350.148322, speed_mps: 10.765715}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
