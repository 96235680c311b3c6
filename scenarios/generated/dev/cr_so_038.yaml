schema: pelorus.scenario/1
name: "cr_so_038"
description: "generated CR_SO (seed 1001, index 38): CR_SO colregs CPA 153.4 m at 827 s"
duration_s: 1070
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 127.166958, speed_mps: 7.51}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.51}
    - {north_m: -6062.964458, east_m: 7997.233051, speed_mps: 7.51}
vessels:
  - name: "CR_SO 1"
    length_m: 23.5
    width_m: 6.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 5891.501798, east_m: 2109.138326, course_deg: 164.2843, speed_mps: 12.042485}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
