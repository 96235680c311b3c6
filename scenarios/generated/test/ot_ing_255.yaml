schema: pelorus.scenario/1
name: "ot_ing_255"
description: "generated OT_ing (seed 2002, index 255): OT_ing colregs CPA 26.4 m at 783 s"
duration_s: 1030
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 69.959506, speed_mps: 7.79}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.79}
    - {north_m: 3434.963508, east_m: 9416.771601, speed_mps: 7.79}
vessels:
  - name: "OT_ing 1"
    length_m: 16
    width_m: 4.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1123.825742, east_m: 4092.355447, course_deg: 58.675247, speed_mps: 2.435299}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
