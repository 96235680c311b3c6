schema: pelorus.scenario/1
name: "ho_066"
description: "generated HO (seed 3003, index 66): HO colregs CPA 127.5 m at 488 s"
duration_s: 730
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 179.08454, speed_mps: 7.08}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.08}
    - {north_m: -7167.485011, east_m: 114.530266, speed_mps: 7.08}
vessels:
  - name: "HO 1"
    length_m: 13.9
    width_m: 4.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -5099.326032, east_m: 968.755791, course_deg: 334.708718, speed_mps: 3.780784}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
