schema: pelorus.scenario/1
name: "ho_120"
description: "generated HO (seed 2002, index 120): HO colregs CPA 145.7 m at 760 s"
duration_s: 1000
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 159.1578, speed_mps: 5.23}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.23}
    - {north_m: -6756.896828, east_m: 2572.400678, speed_mps: 5.23}
vessels:
  - name: "HO 1"
    length_m: 29.1
    width_m: 10.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4999.77697, east_m: 1238.054509, course_deg: 1.623127, speed_mps: 1.642409}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
