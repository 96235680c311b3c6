schema: pelorus.scenario/1
name: "cr_gw_171"
description: "generated CR_GW (seed 3003, index 171): CR_GW colregs CPA 60.5 m at 507 s"
duration_s: 750
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 135.178123, speed_mps: 3.85}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.85}
    - {north_m: -3466.711782, east_m: 3445.223602, speed_mps: 3.85}
vessels:
  - name: "CR_GW 1"
    length_m: 18
    width_m: 5.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2405.869866, east_m: 506.478009, course_deg: 42.022198, speed_mps: 2.737696}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
