schema: pelorus.scenario/1
name: "ho_016"
description: "generated HO (seed 3003, index 16): HO colregs CPA 52 m at 303 s"
duration_s: 550
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 269.899735, speed_mps: 6.86}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.86}
    - {north_m: -10.102458, east_m: -5772.991161, speed_mps: 6.86}
vessels:
  - name: "HO 1"
    length_m: 27.7
    width_m: 9.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -78.979397, east_m: -4682.444489, course_deg: 89.48583, speed_mps: 8.60163}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
