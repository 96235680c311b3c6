schema: pelorus.scenario/1
name: "cr_gw_265"
description: "generated CR_GW (seed 3003, index 265): CR_GW colregs CPA 76.3 m at 774 s"
duration_s: 1020
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 148.756865, speed_mps: 5.61}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.61}
    - {north_m: -6602.280372, east_m: 4005.279857, speed_mps: 5.61}
vessels:
  - name: "CR_GW 1"
    length_m: 11.5
    width_m: 2.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3043.977543, east_m: -3505.269008, course_deg: 97.121418, speed_mps: 7.562182}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
