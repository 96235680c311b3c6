schema: pelorus.scenario/1
name: "ot_en_286"
description: "generated OT_en (seed 2002, index 286): OT_en non_cooperating CPA 249.6 m at 419 s"
duration_s: 660
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 89.465374, speed_mps: 4.46}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.46}
    - {north_m: 46.127949, east_m: 4943.384789, speed_mps: 4.46}
vessels:
  - name: "OT_en 1"
    length_m: 34.7
    width_m: 7.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2968.394096, east_m: -1693.698131, course_deg: 132.519804, speed_mps: 10.810256}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
