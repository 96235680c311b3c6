schema: pelorus.scenario/1
name: "ho_006"
description: "generated HO (seed 2002, index 6): HO colregs CPA 17.1 m at 708 s"
duration_s: 950
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 74.928424, speed_mps: 4.75}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.75}
    - {north_m: 1693.416133, east_m: 6288.481379, speed_mps: 4.75}
vessels:
  - name: "HO 1"
    length_m: 8
    width_m: 1.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2239.078139, east_m: 4515.383411, course_deg: 223.356038, speed_mps: 2.617954}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
