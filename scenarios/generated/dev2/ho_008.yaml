schema: pelorus.scenario/1
name: "ho_008"
description: "generated HO (seed 3003, index 8): HO colregs CPA 200 m at 691 s"
duration_s: 940
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 235.573992, speed_mps: 6.03}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.03}
    - {north_m: -4335.151617, east_m: -6325.168116, speed_mps: 6.03}
vessels:
  - name: "HO 1"
    length_m: 23.7
    width_m: 6.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4161.763343, east_m: -4591.637754, course_deg: 37.811751, speed_mps: 3.024995}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
