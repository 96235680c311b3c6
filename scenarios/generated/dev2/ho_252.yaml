schema: pelorus.scenario/1
name: "ho_252"
description: "generated HO (seed 3003, index 252): HO colregs CPA 26.6 m at 470 s"
duration_s: 720
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 28.198865, speed_mps: 5.74}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.74}
    - {north_m: 5404.915215, east_m: 2897.95227, speed_mps: 5.74}
vessels:
  - name: "HO 1"
    length_m: 21.6
    width_m: 6.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 5198.500937, east_m: 1255.762251, course_deg: 179.083997, speed_mps: 6.013375}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
