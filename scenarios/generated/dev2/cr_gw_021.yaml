schema: pelorus.scenario/1
name: "cr_gw_021"
description: "generated CR_GW (seed 3003, index 21): CR_GW colregs CPA 47.8 m at 809 s"
duration_s: 1050
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 38.868411, speed_mps: 7.55}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.55}
    - {north_m: 7729.444706, east_m: 6229.842758, speed_mps: 7.55}
vessels:
  - name: "CR_GW 1"
    length_m: 10.8
    width_m: 2.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2909.588425, east_m: 4478.512483, course_deg: 341.075426, speed_mps: 2.360095}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
