schema: pelorus.scenario/1
name: "ho_084"
description: "generated HO (seed 1001, index 84): HO colregs CPA 119 m at 328 s"
duration_s: 570
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 138.717137, speed_mps: 7.63}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.63}
    - {north_m: -4771.10425, east_m: 4188.989741, speed_mps: 7.63}
vessels:
  - name: "HO 1"
    length_m: 17.8
    width_m: 4.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4249.54882, east_m: 4694.111192, course_deg: 306.130989, speed_mps: 11.765516}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
