schema: pelorus.scenario/1
name: "ho_156"
description: "generated HO (seed 3003, index 156): HO non_cooperating CPA 231.2 m at 668 s"
duration_s: 910
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 23.228722, speed_mps: 5.45}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.45}
    - {north_m: 6395.34721, east_m: 2744.845045, speed_mps: 5.45}
vessels:
  - name: "HO 1"
    length_m: 10.9
    width_m: 3.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4836.712033, east_m: 3062.586174, course_deg: 221.601927, speed_mps: 3.215688}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
