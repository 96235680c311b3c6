schema: pelorus.scenario/1
name: "cr_gw_017"
description: "generated CR_GW (seed 3003, index 17): CR_GW colregs CPA 40.1 m at 446 s"
duration_s: 690
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 229.013419, speed_mps: 6.48}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.48}
    - {north_m: -4244.345224, east_m: -4884.870833, speed_mps: 6.48}
vessels:
  - name: "CR_GW 1"
    length_m: 33.7
    width_m: 9.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1853.187413, east_m: -5674.788507, course_deg: 136.660418, speed_mps: 11.433772}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
