schema: pelorus.scenario/1
name: "cr_so_068"
description: "generated CR_SO (seed 2002, index 68): CR_SO colregs CPA 104.6 m at 659 s"
duration_s: 900
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 119.547925, speed_mps: 4.52}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.52}
    - {north_m: -2992.442659, east_m: 5278.817191, speed_mps: 4.52}
vessels:
  - name: "CR_SO 1"
    length_m: 14.7
    width_m: 3.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -835.094522, east_m: 4190.24939, course_deg: 245.496675, speed_mps: 2.696251}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
