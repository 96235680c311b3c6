schema: pelorus.scenario/1
name: "ho_206"
description: "generated HO (seed 3003, index 206): HO colregs CPA 234.7 m at 373 s"
duration_s: 620
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 267.624814, speed_mps: 6.89}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.89}
    - {north_m: -259.921801, east_m: -6266.411724, speed_mps: 6.89}
vessels:
  - name: "HO 1"
    length_m: 34.7
    width_m: 9.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 359.94936, east_m: -5189.319633, course_deg: 105.093475, speed_mps: 7.201995}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
