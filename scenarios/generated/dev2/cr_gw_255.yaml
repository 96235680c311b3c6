schema: pelorus.scenario/1
name: "cr_gw_255"
description: "generated CR_GW (seed 3003, index 255): CR_GW colregs CPA 69 m at 703 s"
duration_s: 950
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 322.782937, speed_mps: 6.08}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.08}
    - {north_m: 6192.4163, east_m: -4703.20703, speed_mps: 6.08}
vessels:
  - name: "CR_GW 1"
    length_m: 12.5
    width_m: 2.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 5779.275096, east_m: -1816.378991, course_deg: 196.589007, speed_mps: 3.498704}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
