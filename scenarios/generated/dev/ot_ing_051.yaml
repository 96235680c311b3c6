schema: pelorus.scenario/1
name: "ot_ing_051"
description: "generated OT_ing (seed 1001, index 51): OT_ing colregs CPA 93.2 m at 594 s"
duration_s: 840
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 225.534532, speed_mps: 5.16}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.16}
    - {north_m: -4437.115835, east_m: -4520.688711, speed_mps: 5.16}
vessels:
  - name: "OT_ing 1"
    length_m: 11.7
    width_m: 3.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1382.170551, east_m: -2181.931408, course_deg: 177.092349, speed_mps: 1.423563}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
