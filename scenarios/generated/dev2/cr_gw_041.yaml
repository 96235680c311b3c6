schema: pelorus.scenario/1
name: "cr_gw_041"
description: "generated CR_GW (seed 3003, index 41): CR_GW colregs CPA 18.6 m at 855 s"
duration_s: 1100
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 222.231902, speed_mps: 3.26}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.26}
    - {north_m: -4136.044611, east_m: -3754.534721, speed_mps: 3.26}
vessels:
  - name: "CR_GW 1"
    length_m: 23.7
    width_m: 5.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1796.8519, east_m: -1195.216916, course_deg: 190.169172, speed_mps: 4.598852}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
