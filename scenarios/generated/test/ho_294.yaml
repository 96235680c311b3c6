schema: pelorus.scenario/1
name: "ho_294"
description: "generated HO (seed 2002, index 294): HO colregs CPA 42.1 m at 812 s"
duration_s: 1060
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 293.813485, speed_mps: 3.27}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.27}
    - {north_m: 2207.036312, east_m: -5000.833246, speed_mps: 3.27}
vessels:
  - name: "HO 1"
    length_m: 37.4
    width_m: 11.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 938.496432, east_m: -3390.511676, course_deg: 84.420981, speed_mps: 1.176343}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
