schema: pelorus.scenario/1
name: "ho_290"
description: "generated HO (seed 3003, index 290): HO colregs CPA 10.8 m at 318 s"
duration_s: 560
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 291.723342, speed_mps: 5.87}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.87}
    - {north_m: 1956.92624, east_m: -4911.712892, speed_mps: 5.87}
vessels:
  - name: "HO 1"
    length_m: 33
    width_m: 9.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2365.959828, east_m: -4032.914703, course_deg: 126.303816, speed_mps: 8.935592}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
