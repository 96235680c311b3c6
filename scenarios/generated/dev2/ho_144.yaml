schema: pelorus.scenario/1
name: "ho_144"
description: "generated HO (seed 3003, index 144): HO non_cooperating CPA 98.7 m at 647 s"
duration_s: 890
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 56.763597, speed_mps: 3.55}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.55}
    - {north_m: 2827.894892, east_m: 4315.489628, speed_mps: 3.55}
vessels:
  - name: "HO 1"
    length_m: 22.8
    width_m: 7.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2348.647848, east_m: 4182.225336, course_deg: 242.019867, speed_mps: 3.864287}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
