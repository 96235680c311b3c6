schema: pelorus.scenario/1
name: "ho_020"
description: "generated HO (seed 3003, index 20): HO colregs CPA 234.5 m at 382 s"
duration_s: 630
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 35.602374, speed_mps: 4.94}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.94}
    - {north_m: 4156.610389, east_m: 2976.101294, speed_mps: 4.94}
vessels:
  - name: "HO 1"
    length_m: 11
    width_m: 2.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1899.220803, east_m: 1594.790197, course_deg: 211.323214, speed_mps: 1.524322}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
