schema: pelorus.scenario/1
name: "ho_270"
description: "generated HO (seed 3003, index 270): HO colregs CPA 58.4 m at 721 s"
duration_s: 970
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 34.034782, speed_mps: 6.12}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.12}
    - {north_m: 6576.878445, east_m: 4441.971959, speed_mps: 6.12}
vessels:
  - name: "HO 1"
    length_m: 33.7
    width_m: 12
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4450.759789, east_m: 4098.924404, course_deg: 242.257348, speed_mps: 2.487796}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
