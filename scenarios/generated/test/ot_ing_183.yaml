schema: pelorus.scenario/1
name: "ot_ing_183"
description: "generated OT_ing (seed 2002, index 183): OT_ing colregs CPA 183 m at 862 s"
duration_s: 1110
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 200.659395, speed_mps: 7.77}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.77}
    - {north_m: -9941.471265, east_m: -3748.519598, speed_mps: 7.77}
vessels:
  - name: "OT_ing 1"
    length_m: 23.7
    width_m: 8.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2604.535548, east_m: -2021.047182, course_deg: 183.094532, speed_mps: 4.395425}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
