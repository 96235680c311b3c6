schema: pelorus.scenario/1
name: "ho_126"
description: "generated HO (seed 3003, index 126): HO colregs CPA 69.4 m at 689 s"
duration_s: 930
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 181.166172, speed_mps: 3.77}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.77}
    - {north_m: -5504.959543, east_m: -112.060892, speed_mps: 3.77}
vessels:
  - name: "HO 1"
    length_m: 21
    width_m: 5.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -5198.707243, east_m: 125.571779, course_deg: 354.556605, speed_mps: 3.79136}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
