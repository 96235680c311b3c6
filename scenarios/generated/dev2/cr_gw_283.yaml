schema: pelorus.scenario/1
name: "cr_gw_283"
description: "generated CR_GW (seed 3003, index 283): CR_GW colregs CPA 236.8 m at 886 s"
duration_s: 1130
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 294.991424, speed_mps: 5.55}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.55}
    - {north_m: 3494.564888, east_m: -7497.047985, speed_mps: 5.55}
vessels:
  - name: "CR_GW 1"
    length_m: 13.4
    width_m: 3.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3011.260134, east_m: -2257.676799, course_deg: 246.045821, speed_mps: 2.959867}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
