schema: pelorus.scenario/1
name: "ho_140"
description: "generated HO (seed 3003, index 140): HO colregs CPA 13.6 m at 456 s"
duration_s: 700
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 281.54597, speed_mps: 4.98}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.98}
    - {north_m: 1098.045358, east_m: -5374.987664, speed_mps: 4.98}
vessels:
  - name: "HO 1"
    length_m: 14.3
    width_m: 3.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1966.374156, east_m: -5428.563255, course_deg: 115.481005, speed_mps: 7.772243}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
