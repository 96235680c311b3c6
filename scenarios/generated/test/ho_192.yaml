schema: pelorus.scenario/1
name: "ho_192"
description: "generated HO (seed 2002, index 192): HO colregs CPA 258.1 m at 520 s"
duration_s: 770
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 10.421626, speed_mps: 3.7}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.7}
    - {north_m: 4769.007325, east_m: 877.137467, speed_mps: 3.7}
vessels:
  - name: "HO 1"
    length_m: 19.7
    width_m: 4.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4715.473562, east_m: 1100.450396, course_deg: 199.983672, speed_mps: 5.624119}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
