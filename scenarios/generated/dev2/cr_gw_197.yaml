schema: pelorus.scenario/1
name: "cr_gw_197"
description: "generated CR_GW (seed 3003, index 197): CR_GW colregs CPA 265.3 m at 568 s"
duration_s: 810
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 34.364627, speed_mps: 3.28}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.28}
    - {north_m: 3844.012085, east_m: 2628.565642, speed_mps: 3.28}
vessels:
  - name: "CR_GW 1"
    length_m: 37.2
    width_m: 8.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -408.581375, east_m: 2935.20173, course_deg: 311.566501, speed_mps: 4.461713}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
