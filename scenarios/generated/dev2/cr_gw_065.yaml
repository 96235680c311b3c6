schema: pelorus.scenario/1
name: "cr_gw_065"
description: "generated CR_GW (seed 3003, index 65): CR_GW colregs CPA 13.1 m at 439 s"
duration_s: 680
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 274.627144, speed_mps: 7.55}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.55}
    - {north_m: 575.507969, east_m: -7110.748665, speed_mps: 7.55}
vessels:
  - name: "CR_GW 1"
    length_m: 27.3
    width_m: 6.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4012.794231, east_m: -2175.863541, course_deg: 196.858537, speed_mps: 8.936625}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
