schema: pelorus.scenario/1
name: "cr_gw_103"
description: "generated CR_GW (seed 3003, index 103): CR_GW colregs CPA 13.8 m at 327 s"
duration_s: 570
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 147.622036, speed_mps: 7.71}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.71}
    - {north_m: -5400.541178, east_m: 3424.374844, speed_mps: 7.71}
vessels:
  - name: "CR_GW 1"
    length_m: 11.5
    width_m: 2.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4209.547504, east_m: -113.160798, course_deg: 34.85826, speed_mps: 7.755245}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
