schema: pelorus.scenario/1
name: "cr_so_194"
description: "generated CR_SO (seed 2002, index 194): CR_SO colregs CPA 168.7 m at 675 s"
duration_s: 920
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 46.372352, speed_mps: 7.45}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.45}
    - {north_m: 6108.98476, east_m: 6408.870509, speed_mps: 7.45}
vessels:
  - name: "CR_SO 1"
    length_m: 21
    width_m: 5.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 5184.332496, east_m: 3863.676389, course_deg: 182.722177, speed_mps: 2.688051}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
