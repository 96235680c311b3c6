schema: pelorus.scenario/1
name: "cr_gw_283"
description: "generated CR_GW (seed 2002, index 283): CR_GW colregs CPA 83.3 m at 704 s"
duration_s: 950
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 133.357385, speed_mps: 4.54}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.54}
    - {north_m: -4334.170641, east_m: 4590.090833, speed_mps: 4.54}
vessels:
  - name: "CR_GW 1"
    length_m: 14.8
    width_m: 4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3422.031675, east_m: 1174.766785, course_deg: 44.408632, speed_mps: 2.493108}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
