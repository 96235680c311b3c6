schema: pelorus.scenario/1
name: "ho_198"
description: "generated HO (seed 3003, index 198): HO colregs CPA 80.1 m at 482 s"
duration_s: 730
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 210.813842, speed_mps: 4.17}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.17}
    - {north_m: -4332.055517, east_m: -2583.842063, speed_mps: 4.17}
vessels:
  - name: "HO 1"
    length_m: 36.2
    width_m: 11.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4858.619523, east_m: -1242.15323, course_deg: 5.320799, speed_mps: 6.482374}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
