schema: pelorus.scenario/1
name: "cr_gw_043"
description: "generated CR_GW (seed 2002, index 43): CR_GW colregs CPA 267.3 m at 678 s"
duration_s: 920
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 183.967246, speed_mps: 5.05}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.05}
    - {north_m: -6630.074623, east_m: -459.811363, speed_mps: 5.05}
vessels:
  - name: "CR_GW 1"
    length_m: 31.4
    width_m: 6.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1971.263093, east_m: -1922.678594, course_deg: 131.624197, speed_mps: 3.663586}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
