schema: pelorus.scenario/1
name: "ot_en_100"
description: "generated OT_en (seed 2002, index 100): OT_en colregs CPA 168.6 m at 947 s"
duration_s: 1190
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 13.044208, speed_mps: 3.01}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.01}
    - {north_m: 5437.865809, east_m: 1259.850408, speed_mps: 3.01}
vessels:
  - name: "OT_en 1"
    length_m: 10.9
    width_m: 3.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2610.845052, east_m: 2552.431303, course_deg: 338.970988, speed_mps: 5.955398}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
