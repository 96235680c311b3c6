schema: pelorus.scenario/1
name: "ho_108"
description: "generated HO (seed 3003, index 108): HO colregs CPA 175.7 m at 411 s"
duration_s: 660
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 358.759317, speed_mps: 5.24}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.24}
    - {north_m: 5457.120338, east_m: -118.187019, speed_mps: 5.24}
vessels:
  - name: "HO 1"
    length_m: 19.6
    width_m: 5.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3793.052363, east_m: 855.032037, course_deg: 203.564887, speed_mps: 4.434398}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
