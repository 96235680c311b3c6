schema: pelorus.scenario/1
name: "ho_164"
description: "generated HO (seed 3003, index 164): HO colregs CPA 214.3 m at 718 s"
duration_s: 960
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 85.498384, speed_mps: 6}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6}
    - {north_m: 609.060751, east_m: 7736.061336, speed_mps: 6}
vessels:
  - name: "HO 1"
    length_m: 36.9
    width_m: 10.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 111.272403, east_m: 6932.036004, course_deg: 279.50584, speed_mps: 3.720471}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
