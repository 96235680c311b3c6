schema: pelorus.scenario/1
name: "cr_gw_023"
description: "generated CR_GW (seed 3003, index 23): CR_GW colregs CPA 218.8 m at 423 s"
duration_s: 670
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 198.808211, speed_mps: 7.79}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.79}
    - {north_m: -6833.811537, east_m: -2327.512055, speed_mps: 7.79}
vessels:
  - name: "CR_GW 1"
    length_m: 13.1
    width_m: 3.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3818.654531, east_m: -1790.643096, course_deg: 57.150031, speed_mps: 2.589301}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
