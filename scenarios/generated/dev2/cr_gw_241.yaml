schema: pelorus.scenario/1
name: "cr_gw_241"
description: "generated CR_GW (seed 3003, index 241): CR_GW colregs CPA 93.6 m at 632 s"
duration_s: 880
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 212.186578, speed_mps: 7.24}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.24}
    - {north_m: -7084.696997, east_m: -4459.154393, speed_mps: 7.24}
vessels:
  - name: "CR_GW 1"
    length_m: 27.5
    width_m: 6.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -411.489665, east_m: -6472.602005, course_deg: 129.89684, speed_mps: 8.307543}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
