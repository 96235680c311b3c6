schema: pelorus.scenario/1
name: "cr_gw_049"
description: "generated CR_GW (seed 1001, index 49): CR_GW colregs CPA 169.8 m at 695 s"
duration_s: 940
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 248.069964, speed_mps: 6.48}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.48}
    - {north_m: -3021.85393, east_m: -7505.725565, speed_mps: 6.48}
vessels:
  - name: "CR_GW 1"
    length_m: 17.5
    width_m: 3.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2991.254996, east_m: -6960.026318, course_deg: 150.707085, speed_mps: 7.96123}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
