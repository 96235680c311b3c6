schema: pelorus.scenario/1
name: "ot_ing_129"
description: "generated OT_ing (seed 2002, index 129): OT_ing colregs CPA 238.4 m at 1411 s"
duration_s: 1660
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 205.80593, speed_mps: 5.71}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.71}
    - {north_m: -10333.881927, east_m: -4996.913274, speed_mps: 5.71}
vessels:
  - name: "OT_ing 1"
    length_m: 32.4
    width_m: 9.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4460.378493, east_m: -1085.26294, course_deg: 217.468909, speed_mps: 2.556172}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
