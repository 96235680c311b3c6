schema: pelorus.scenario/1
name: "ho_252"
description: "generated HO (seed 2002, index 252): HO colregs CPA 184.7 m at 594 s"
duration_s: 840
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 167.022443, speed_mps: 4.17}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.17}
    - {north_m: -5362.248067, east_m: 1235.760297, speed_mps: 4.17}
vessels:
  - name: "HO 1"
    length_m: 27.7
    width_m: 8.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3895.740095, east_m: 1185.921318, course_deg: 343.562331, speed_mps: 2.678766}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
