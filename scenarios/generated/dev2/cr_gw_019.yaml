schema: pelorus.scenario/1
name: "cr_gw_019"
description: "generated CR_GW (seed 3003, index 19): CR_GW colregs CPA 228.1 m at 522 s"
duration_s: 770
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 194.270174, speed_mps: 4.63}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.63}
    - {north_m: -5393.384276, east_m: -1371.766767, speed_mps: 4.63}
vessels:
  - name: "CR_GW 1"
    length_m: 29
    width_m: 10
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3762.433024, east_m: -2804.900288, course_deg: 61.853747, speed_mps: 5.185314}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
