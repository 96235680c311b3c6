schema: pelorus.scenario/1
name: "cr_gw_085"
description: "generated CR_GW (seed 3003, index 85): CR_GW colregs CPA 104.2 m at 856 s"
duration_s: 1100
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 87.59584, speed_mps: 3.74}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.74}
    - {north_m: 256.471308, east_m: 6108.618376, speed_mps: 3.74}
vessels:
  - name: "CR_GW 1"
    length_m: 21.3
    width_m: 6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3463.201787, east_m: 2752.798486, course_deg: 5.894304, speed_mps: 4.148278}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
