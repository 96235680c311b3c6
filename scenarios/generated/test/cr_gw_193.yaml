schema: pelorus.scenario/1
name: "cr_gw_193"
description: "generated CR_GW (seed 2002, index 193): CR_GW non_cooperating CPA 158.9 m at 496 s"
duration_s: 740
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 309.720589, speed_mps: 3.53}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.53}
    - {north_m: 2947.399925, east_m: -3547.565718, speed_mps: 3.53}
vessels:
  - name: "CR_GW 1"
    length_m: 26.1
    width_m: 6.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3163.22481, east_m: -113.369621, course_deg: 207.925644, speed_mps: 4.628719}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
