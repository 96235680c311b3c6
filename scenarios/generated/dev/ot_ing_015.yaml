schema: pelorus.scenario/1
name: "ot_ing_015"
description: "generated OT_ing (seed 1001, index 15): OT_ing colregs CPA 14.4 m at 1011 s"
duration_s: 1260
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 64.044217, speed_mps: 6.12}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.12}
    - {north_m: 4250.372649, east_m: 8731.651492, speed_mps: 6.12}
vessels:
  - name: "OT_ing 1"
    length_m: 30.6
    width_m: 8.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -163.226907, east_m: 3785.104986, course_deg: 31.915837, speed_mps: 3.328998}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
