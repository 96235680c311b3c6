schema: pelorus.scenario/1
name: "cr_gw_115"
description: "generated CR_GW (seed 1001, index 115): CR_GW colregs CPA 142.7 m at 424 s"
duration_s: 670
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 142.78775, speed_mps: 5.4}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.4}
    - {north_m: -4474.178774, east_m: 3397.594487, speed_mps: 5.4}
vessels:
  - name: "CR_GW 1"
    length_m: 17.8
    width_m: 5.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4110.601026, east_m: 520.000708, course_deg: 23.62516, speed_mps: 5.924522}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
