schema: pelorus.scenario/1
name: "ho_060"
description: "generated HO (seed 2002, index 60): HO colregs CPA 210 m at 564 s"
duration_s: 810
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 9.482874, speed_mps: 4.11}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.11}
    - {north_m: 5256.277262, east_m: 877.98414, speed_mps: 4.11}
vessels:
  - name: "HO 1"
    length_m: 12.4
    width_m: 4.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4089.946675, east_m: 362.551002, course_deg: 186.069712, speed_mps: 3.168431}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
