schema: pelorus.scenario/1
name: "cr_gw_245"
description: "generated CR_GW (seed 3003, index 245): CR_GW colregs CPA 16.7 m at 545 s"
duration_s: 790
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 168.4493, speed_mps: 6.1}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.1}
    - {north_m: -6680.90096, east_m: 1365.402269, speed_mps: 6.1}
vessels:
  - name: "CR_GW 1"
    length_m: 16.5
    width_m: 3.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4628.407778, east_m: -121.247323, course_deg: 29.267135, speed_mps: 2.891226}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
