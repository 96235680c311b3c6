schema: pelorus.scenario/1
name: "cr_gw_101"
description: "generated CR_GW (seed 3003, index 101): CR_GW colregs CPA 38.6 m at 549 s"
duration_s: 790
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 308.892692, speed_mps: 7.82}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.82}
    - {north_m: 5134.544544, east_m: -6364.971733, speed_mps: 7.82}
vessels:
  - name: "CR_GW 1"
    length_m: 29
    width_m: 9.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4103.876466, east_m: -16.684381, course_deg: 247.333937, speed_mps: 6.639137}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
