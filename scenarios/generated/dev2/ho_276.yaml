schema: pelorus.scenario/1
name: "ho_276"
description: "generated HO (seed 3003, index 276): HO colregs CPA 63.8 m at 453 s"
duration_s: 700
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 104.745103, speed_mps: 3.37}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.37}
    - {north_m: -1109.449614, east_m: 4215.448084, speed_mps: 3.37}
vessels:
  - name: "HO 1"
    length_m: 15.3
    width_m: 3.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1203.969312, east_m: 2460.607423, course_deg: 312.414871, speed_mps: 2.852763}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
