schema: pelorus.scenario/1
name: "ho_216"
description: "generated HO (seed 3003, index 216): HO colregs CPA 83.4 m at 432 s"
duration_s: 680
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 337.611464, speed_mps: 7.16}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.16}
    - {north_m: 6351.0454, east_m: -2616.22548, speed_mps: 7.16}
vessels:
  - name: "HO 1"
    length_m: 8.3
    width_m: 2.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 6371.48924, east_m: -4058.80448, course_deg: 139.589663, speed_mps: 10.532756}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
