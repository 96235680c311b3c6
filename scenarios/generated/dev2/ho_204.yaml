schema: pelorus.scenario/1
name: "ho_204"
description: "generated HO (seed 3003, index 204): HO non_cooperating CPA 175.6 m at 351 s"
duration_s: 600
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 357.760042, speed_mps: 3.17}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.17}
    - {north_m: 3899.01849, east_m: -152.508416, speed_mps: 3.17}
vessels:
  - name: "HO 1"
    length_m: 12.1
    width_m: 2.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2709.535087, east_m: 519.138646, course_deg: 193.485371, speed_mps: 4.745609}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
