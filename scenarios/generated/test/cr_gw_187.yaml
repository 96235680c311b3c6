schema: pelorus.scenario/1
name: "cr_gw_187"
description: "generated CR_GW (seed 2002, index 187): CR_GW colregs CPA 37.9 m at 378 s"
duration_s: 620
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 209.901895, speed_mps: 6.24}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.24}
    - {north_m: -5087.546889, east_m: -2925.693096, speed_mps: 6.24}
vessels:
  - name: "CR_GW 1"
    length_m: 20.8
    width_m: 4.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1666.559824, east_m: -3001.266777, course_deg: 154.245233, speed_mps: 10.997403}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
