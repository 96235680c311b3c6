schema: pelorus.scenario/1
name: "cr_so_272"
description: "generated CR_SO (seed 2002, index 272): CR_SO colregs CPA 36.4 m at 658 s"
duration_s: 900
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 113.135105, speed_mps: 7.83}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.83}
    - {north_m: -3554.571841, east_m: 8319.448781, speed_mps: 7.83}
vessels:
  - name: "CR_SO 1"
    length_m: 32.8
    width_m: 11.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -533.773949, east_m: 5779.227176, course_deg: 214.269803, speed_mps: 2.808456}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
