schema: pelorus.scenario/1
name: "cr_so_098"
description: "generated CR_SO (seed 1001, index 98): CR_SO colregs CPA 70.4 m at 838 s"
duration_s: 1080
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 281.861727, speed_mps: 5.37}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.37}
    - {north_m: 1603.211757, east_m: -7633.051305, speed_mps: 5.37}
vessels:
  - name: "CR_SO 1"
    length_m: 7.1
    width_m: 1.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2330.78146, east_m: 198.738217, course_deg: 305.723594, speed_mps: 6.662125}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
