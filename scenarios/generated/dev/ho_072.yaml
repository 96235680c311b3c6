schema: pelorus.scenario/1
name: "ho_072"
description: "generated HO (seed 1001, index 72): HO colregs CPA 38 m at 306 s"
duration_s: 550
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 340.595517, speed_mps: 7.85}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.85}
    - {north_m: 5958.64495, east_m: -2098.894139, speed_mps: 7.85}
vessels:
  - name: "HO 1"
    length_m: 17.7
    width_m: 3.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 5540.453314, east_m: -2175.44165, course_deg: 157.801182, speed_mps: 11.614113}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
