schema: pelorus.scenario/1
name: "ho_250"
description: "generated HO (seed 3003, index 250): HO colregs CPA 165.6 m at 871 s"
duration_s: 1120
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 320.965713, speed_mps: 3.31}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.31}
    - {north_m: 4433.17733, east_m: -3594.310866, speed_mps: 3.31}
vessels:
  - name: "HO 1"
    length_m: 29.1
    width_m: 8.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4107.690027, east_m: -2483.567693, course_deg: 164.969686, speed_mps: 2.316932}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
