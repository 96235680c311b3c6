schema: pelorus.scenario/1
name: "cr_so_254"
description: "generated CR_SO (seed 2002, index 254): CR_SO colregs CPA 64.4 m at 493 s"
duration_s: 740
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 14.213685, speed_mps: 4.89}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.89}
    - {north_m: 5446.596296, east_m: 1379.584992, speed_mps: 4.89}
vessels:
  - name: "CR_SO 1"
    length_m: 10.5
    width_m: 2.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1164.473658, east_m: -1918.465551, course_deg: 65.715759, speed_mps: 5.511592}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
