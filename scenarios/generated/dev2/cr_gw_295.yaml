schema: pelorus.scenario/1
name: "cr_gw_295"
description: "generated CR_GW (seed 3003, index 295): CR_GW colregs CPA 180.1 m at 625 s"
duration_s: 870
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 60.546116, speed_mps: 5.68}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.68}
    - {north_m: 3413.343489, east_m: 6044.410375, speed_mps: 5.68}
vessels:
  - name: "CR_GW 1"
    length_m: 21.2
    width_m: 6.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -206.329983, east_m: 3794.045239, course_deg: 338.264157, speed_mps: 3.051978}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
