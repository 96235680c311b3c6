schema: pelorus.scenario/1
name: "cr_gw_269"
description: "generated CR_GW (seed 3003, index 269): CR_GW colregs CPA 62.6 m at 630 s"
duration_s: 880
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 145.309318, speed_mps: 3.82}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.82}
    - {north_m: -4408.503818, east_m: 3051.53218, speed_mps: 3.82}
vessels:
  - name: "CR_GW 1"
    length_m: 26.2
    width_m: 8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4224.232486, east_m: -2198.655888, course_deg: 57.110754, speed_mps: 6.636493}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
