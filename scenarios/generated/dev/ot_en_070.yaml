schema: pelorus.scenario/1
name: "ot_en_070"
description: "generated OT_en (seed 1001, index 70): OT_en colregs CPA 140.1 m at 492 s"
duration_s: 740
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 6.592736, speed_mps: 4.39}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.39}
    - {north_m: 5213.892734, east_m: 602.59814, speed_mps: 4.39}
vessels:
  - name: "OT_en 1"
    length_m: 35.5
    width_m: 7.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1268.09185, east_m: -1635.094411, course_deg: 30.749216, speed_mps: 7.799603}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
