schema: pelorus.scenario/1
name: "cr_gw_175"
description: "generated CR_GW (seed 3003, index 175): CR_GW colregs CPA 95.8 m at 333 s"
duration_s: 580
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 334.447255, speed_mps: 6.22}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.22}
    - {north_m: 5059.112702, east_m: -2418.79235, speed_mps: 6.22}
vessels:
  - name: "CR_GW 1"
    length_m: 17.4
    width_m: 4.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1183.66091, east_m: 2116.007101, course_deg: 284.123637, speed_mps: 9.462773}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
