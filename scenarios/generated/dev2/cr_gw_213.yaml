schema: pelorus.scenario/1
name: "cr_gw_213"
description: "generated CR_GW (seed 3003, index 213): CR_GW colregs CPA 207.1 m at 702 s"
duration_s: 950
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 140.957947, speed_mps: 3.61}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.61}
    - {north_m: -4217.004999, east_m: 3419.991094, speed_mps: 3.61}
vessels:
  - name: "CR_GW 1"
    length_m: 33
    width_m: 11.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -5153.555593, east_m: 1629.522372, course_deg: 2.93712, speed_mps: 4.622397}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
