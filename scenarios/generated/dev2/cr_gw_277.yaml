schema: pelorus.scenario/1
name: "cr_gw_277"
description: "generated CR_GW (seed 3003, index 277): CR_GW colregs CPA 238.3 m at 880 s"
duration_s: 1120
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 169.068001, speed_mps: 4.26}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.26}
    - {north_m: -6648.322714, east_m: 1284.116243, speed_mps: 4.26}
vessels:
  - name: "CR_GW 1"
    length_m: 25.5
    width_m: 5.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4351.011577, east_m: -2992.118329, course_deg: 82.281846, speed_mps: 4.46554}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
