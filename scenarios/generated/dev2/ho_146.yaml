schema: pelorus.scenario/1
name: "ho_146"
description: "generated HO (seed 3003, index 146): HO colregs CPA 227.4 m at 616 s"
duration_s: 860
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 57.576437, speed_mps: 7.58}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.58}
    - {north_m: 4567.558938, east_m: 7190.782905, speed_mps: 7.58}
vessels:
  - name: "HO 1"
    length_m: 11
    width_m: 2.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3712.021924, east_m: 6029.992606, course_deg: 234.538054, speed_mps: 3.906864}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
