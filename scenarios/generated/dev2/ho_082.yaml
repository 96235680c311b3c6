schema: pelorus.scenario/1
name: "ho_082"
description: "generated HO (seed 3003, index 82): HO colregs CPA 101.5 m at 322 s"
duration_s: 570
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 74.763712, speed_mps: 6.69}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.69}
    - {north_m: 1527.737042, east_m: 5608.963935, speed_mps: 6.69}
vessels:
  - name: "HO 1"
    length_m: 18.1
    width_m: 4.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 122.801226, east_m: 3903.889403, course_deg: 280.687495, speed_mps: 5.732224}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
