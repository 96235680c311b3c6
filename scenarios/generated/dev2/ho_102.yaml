schema: pelorus.scenario/1
name: "ho_102"
description: "generated HO (seed 3003, index 102): HO colregs CPA 269.3 m at 453 s"
duration_s: 700
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 135.062646, speed_mps: 3.47}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.47}
    - {north_m: -3135.198255, east_m: 3128.349868, speed_mps: 3.47}
vessels:
  - name: "HO 1"
    length_m: 8
    width_m: 1.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3264.017501, east_m: 1896.835471, course_deg: 333.229125, speed_mps: 4.940212}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
