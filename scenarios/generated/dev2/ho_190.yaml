schema: pelorus.scenario/1
name: "ho_190"
description: "generated HO (seed 3003, index 190): HO colregs CPA 79.3 m at 409 s"
duration_s: 650
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 292.873545, speed_mps: 7.72}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.72}
    - {north_m: 2727.886613, east_m: -6466.139391, speed_mps: 7.72}
vessels:
  - name: "HO 1"
    length_m: 36.7
    width_m: 9.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3591.208568, east_m: -6010.209236, course_deg: 126.149349, speed_mps: 9.527814}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
