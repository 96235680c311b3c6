schema: pelorus.scenario/1
name: "ho_170"
description: "generated HO (seed 3003, index 170): HO colregs CPA 132.8 m at 711 s"
duration_s: 960
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 168.629857, speed_mps: 6.73}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.73}
    - {north_m: -8294.748677, east_m: 1668.017092, speed_mps: 6.73}
vessels:
  - name: "HO 1"
    length_m: 25.9
    width_m: 6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -7305.172792, east_m: 2545.649933, course_deg: 330.932107, speed_mps: 4.27354}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
