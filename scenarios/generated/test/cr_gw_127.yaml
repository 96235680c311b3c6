schema: pelorus.scenario/1
name: "cr_gw_127"
description: "generated CR_GW (seed 2002, index 127): CR_GW colregs CPA 234.1 m at 782 s"
duration_s: 1030
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 19.125293, speed_mps: 6.21}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.21}
    - {north_m: 7932.860941, east_m: 2750.921841, speed_mps: 6.21}
vessels:
  - name: "CR_GW 1"
    length_m: 13.4
    width_m: 3.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2057.513265, east_m: 3352.588166, course_deg: 325.659218, speed_mps: 4.240199}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
