schema: pelorus.scenario/1
name: "ho_228"
description: "generated HO (seed 2002, index 228): HO colregs CPA 152.8 m at 412 s"
duration_s: 660
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 256.565021, speed_mps: 7.48}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.48}
    - {north_m: -1611.708227, east_m: -6746.969011, speed_mps: 7.48}
vessels:
  - name: "HO 1"
    length_m: 16.8
    width_m: 4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -177.52163, east_m: -4304.113417, course_deg: 106.578178, speed_mps: 3.283984}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
