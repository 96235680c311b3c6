schema: pelorus.scenario/1
name: "cr_gw_123"
description: "generated CR_GW (seed 3003, index 123): CR_GW colregs CPA 74.4 m at 721 s"
duration_s: 970
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 234.258149, speed_mps: 4.1}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.1}
    - {north_m: -3491.37032, east_m: -4851.274295, speed_mps: 4.1}
vessels:
  - name: "CR_GW 1"
    length_m: 20.9
    width_m: 4.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3524.765208, east_m: -2568.968882, course_deg: 177.483198, speed_mps: 7.228076}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
