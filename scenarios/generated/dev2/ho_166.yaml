schema: pelorus.scenario/1
name: "ho_166"
description: "generated HO (seed 3003, index 166): HO colregs CPA 79.7 m at 582 s"
duration_s: 830
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 96.505803, speed_mps: 5.47}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.47}
    - {north_m: -741.018464, east_m: 6497.984276, speed_mps: 5.47}
vessels:
  - name: "HO 1"
    length_m: 12.5
    width_m: 3.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2117.979685, east_m: 6145.531273, course_deg: 301.811479, speed_mps: 5.968035}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
