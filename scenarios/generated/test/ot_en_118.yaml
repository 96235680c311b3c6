schema: pelorus.scenario/1
name: "ot_en_118"
description: "generated OT_en (seed 2002, index 118): OT_en non_cooperating CPA 28 m at 1325 s"
duration_s: 1570
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 135.90638, speed_mps: 7.24}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.24}
    - {north_m: -9600.086336, east_m: 9301.058251, speed_mps: 7.24}
vessels:
  - name: "OT_en 1"
    length_m: 39.3
    width_m: 10.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2441.489866, east_m: -5366.588816, course_deg: 127.668255, speed_mps: 11.493911}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
