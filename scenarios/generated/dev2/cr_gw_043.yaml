schema: pelorus.scenario/1
name: "cr_gw_043"
description: "generated CR_GW (seed 3003, index 43): CR_GW wrong_way CPA 189.1 m at 747 s"
duration_s: 990
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 167.400058, speed_mps: 3.46}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.46}
    - {north_m: -5294.740008, east_m: 1183.50894, speed_mps: 3.46}
vessels:
  - name: "CR_GW 1"
    length_m: 8.4
    width_m: 1.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -5397.426683, east_m: -2481.235915, course_deg: 49.049237, speed_mps: 5.695085}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: true
