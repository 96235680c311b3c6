schema: pelorus.scenario/1
name: "ms_005"
description: "generated MS (seed 1001, index 5): CR_GW colregs CPA 228.5 m at 341 s; CR_SO colregs CPA 206.5 m at 543 s; CR_GW colregs CPA 50.3 m at 578 s; CR_SO colregs CPA 211.2 m at 306 s"
duration_s: 820
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 173.838376, speed_mps: 7.24}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.24}
    - {north_m: -7890.949727, east_m: 851.884178, speed_mps: 7.24}
vessels:
  - name: "CR_GW 1"
    length_m: 21.2
    width_m: 4.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -5409.647062, east_m: -2367.350396, course_deg: 38.563733, speed_mps: 11.369626}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "CR_SO 2"
    length_m: 28.3
    width_m: 6.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3997.410008, east_m: 1957.017355, course_deg: 277.221059, speed_mps: 2.497598}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "CR_GW 3"
    length_m: 13.1
    width_m: 4.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3294.662856, east_m: -2254.997938, course_deg: 107.446391, speed_mps: 4.829421}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "CR_SO 4"
    length_m: 26.9
    width_m: 6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2932.569625, east_m: 2256.910099, course_deg: 294.768167, speed_mps: 6.646899}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
