schema: pelorus.scenario/1
name: "cr_so_290"
description: "generated CR_SO (seed 2002, index 290): CR_SO colregs CPA 90.2 m at 557 s"
duration_s: 800
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 88.366383, speed_mps: 4.19}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.19}
    - {north_m: 152.575496, east_m: 5349.824737, speed_mps: 4.19}
vessels:
  - name: "CR_SO 1"
    length_m: 12.4
    width_m: 3.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2208.325132, east_m: 3644.958895, course_deg: 213.331496, speed_mps: 4.434351}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
