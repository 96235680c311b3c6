schema: pelorus.scenario/1
name: "cr_gw_175"
description: "generated CR_GW (seed 2002, index 175): CR_GW colregs CPA 19.2 m at 894 s"
duration_s: 1140
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 182.324981, speed_mps: 5.35}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.35}
    - {north_m: -8092.332923, east_m: -328.555727, speed_mps: 5.35}
vessels:
  - name: "CR_GW 1"
    length_m: 9
    width_m: 3.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -193.888499, east_m: -3368.620125, course_deg: 145.392243, speed_mps: 6.25727}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
