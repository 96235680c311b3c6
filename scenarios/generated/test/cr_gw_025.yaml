schema: pelorus.scenario/1
name: "cr_gw_025"
description: "generated CR_GW (seed 2002, index 25): CR_GW colregs CPA 189.6 m at 554 s"
duration_s: 800
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 322.618537, speed_mps: 7.71}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.71}
    - {north_m: 6490.383327, east_m: -4958.946286, speed_mps: 7.71}
vessels:
  - name: "CR_GW 1"
    length_m: 30.7
    width_m: 8.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 6083.387732, east_m: -220.634035, course_deg: 219.245027, speed_mps: 6.230506}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
