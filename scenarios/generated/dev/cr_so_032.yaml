schema: pelorus.scenario/1
name: "cr_so_032"
description: "generated CR_SO (seed 1001, index 32): CR_SO colregs CPA 33.4 m at 745 s"
duration_s: 990
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 37.232352, speed_mps: 6.8}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.8}
    - {north_m: 6952.317107, east_m: 5283.285989, speed_mps: 6.8}
vessels:
  - name: "CR_SO 1"
    length_m: 21.7
    width_m: 6.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4138.990835, east_m: 945.830229, course_deg: 92.726292, speed_mps: 2.803826}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
