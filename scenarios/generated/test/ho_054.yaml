schema: pelorus.scenario/1
name: "ho_054"
description: "generated HO (seed 2002, index 54): HO colregs CPA 134.6 m at 663 s"
duration_s: 910
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 88.050403, speed_mps: 3.64}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.64}
    - {north_m: 180.72956, east_m: 5309.324871, speed_mps: 3.64}
vessels:
  - name: "HO 1"
    length_m: 35.1
    width_m: 11.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1136.824417, east_m: 5042.632406, course_deg: 250.847186, speed_mps: 4.241788}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
