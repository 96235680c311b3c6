schema: pelorus.scenario/1
name: "ho_204"
description: "generated HO (seed 2002, index 204): HO colregs CPA 230.3 m at 792 s"
duration_s: 1040
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 214.969699, speed_mps: 4.02}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.02}
    - {north_m: -5064.889112, east_m: -3542.483158, speed_mps: 4.02}
vessels:
  - name: "HO 1"
    length_m: 27
    width_m: 8.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -7237.974926, east_m: -3197.732154, course_deg: 13.808859, speed_mps: 6.126667}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
