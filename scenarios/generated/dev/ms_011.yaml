schema: pelorus.scenario/1
name: "ms_011"
description: "generated MS (seed 1001, index 11): CR_SO colregs CPA 14.6 m at 766 s; OT_en colregs CPA 245.4 m at 1051 s"
duration_s: 1300
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 53.471647, speed_mps: 4.36}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.36}
    - {north_m: 4564.150856, east_m: 6161.71656, speed_mps: 4.36}
vessels:
  - name: "CR_SO 1"
    length_m: 15.9
    width_m: 3.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3283.910734, east_m: -1769.594199, course_deg: 106.117489, speed_mps: 6.070375}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "OT_en 2"
    length_m: 33.1
    width_m: 11
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4289.011914, east_m: -3115.067286, course_deg: 42.669927, speed_mps: 9.25487}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
