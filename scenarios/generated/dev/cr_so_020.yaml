schema: pelorus.scenario/1
name: "cr_so_020"
description: "generated CR_SO (seed 1001, index 20): CR_SO colregs CPA 218 m at 884 s"
duration_s: 1130
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 81.765579, speed_mps: 4}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4}
    - {north_m: 933.817353, east_m: 6452.781195, speed_mps: 4}
vessels:
  - name: "CR_SO 1"
    length_m: 16.2
    width_m: 4.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4685.329485, east_m: 4976.103082, course_deg: 201.999685, speed_mps: 4.901602}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
