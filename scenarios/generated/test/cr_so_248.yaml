schema: pelorus.scenario/1
name: "cr_so_248"
description: "generated CR_SO (seed 2002, index 248): CR_SO colregs CPA 16.7 m at 505 s"
duration_s: 750
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 149.78439, speed_mps: 3.5}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.5}
    - {north_m: -3996.636982, east_m: 2327.556194, speed_mps: 3.5}
vessels:
  - name: "CR_SO 1"
    length_m: 8.7
    width_m: 2.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1107.341078, east_m: 3810.729961, course_deg: 261.536616, speed_mps: 5.860952}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
