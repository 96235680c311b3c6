schema: pelorus.scenario/1
name: "ot_ing_177"
description: "generated OT_ing (seed 2002, index 177): OT_ing colregs CPA 210.6 m at 658 s"
duration_s: 900
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 228.755963, speed_mps: 7.67}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.67}
    - {north_m: -5869.459107, east_m: -6694.240718, speed_mps: 7.67}
vessels:
  - name: "OT_ing 1"
    length_m: 17.4
    width_m: 6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2685.334535, east_m: -1211.124044, course_deg: 252.836529, speed_mps: 3.813604}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
