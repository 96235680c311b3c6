schema: pelorus.scenario/1
name: "ho_116"
description: "generated HO (seed 3003, index 116): HO colregs CPA 21.3 m at 636 s"
duration_s: 880
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 51.614679, speed_mps: 7.25}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.25}
    - {north_m: 5203.535638, east_m: 6568.684561, speed_mps: 7.25}
vessels:
  - name: "HO 1"
    length_m: 19.8
    width_m: 5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4869.106678, east_m: 4861.839193, course_deg: 212.361798, speed_mps: 3.700792}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
