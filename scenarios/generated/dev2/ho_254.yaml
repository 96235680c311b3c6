schema: pelorus.scenario/1
name: "ho_254"
description: "generated HO (seed 3003, index 254): HO colregs CPA 181 m at 606 s"
duration_s: 850
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 351.141448, speed_mps: 5.35}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.35}
    - {north_m: 6469.398319, east_m: -1008.286487, speed_mps: 5.35}
vessels:
  - name: "HO 1"
    length_m: 24.3
    width_m: 5.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 6697.080836, east_m: -2939.803384, course_deg: 142.691907, speed_mps: 7.094262}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
