schema: pelorus.scenario/1
name: "ho_186"
description: "generated HO (seed 2002, index 186): HO colregs CPA 199.3 m at 707 s"
duration_s: 950
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 9.436406, speed_mps: 3.41}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.41}
    - {north_m: 5168.600054, east_m: 859.030693, speed_mps: 3.41}
vessels:
  - name: "HO 1"
    length_m: 17.5
    width_m: 4.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3924.047941, east_m: -307.628894, course_deg: 161.987934, speed_mps: 2.303518}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
