schema: pelorus.scenario/1
name: "cr_so_086"
description: "generated CR_SO (seed 1001, index 86): CR_SO colregs CPA 170 m at 892 s"
duration_s: 1140
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 218.847508, speed_mps: 5.39}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.39}
    - {north_m: -6343.162142, east_m: -5108.698777, speed_mps: 5.39}
vessels:
  - name: "CR_SO 1"
    length_m: 13
    width_m: 2.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4682.198753, east_m: 2455.007609, course_deg: 278.628767, speed_mps: 6.37021}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
