schema: pelorus.scenario/1
name: "ho_096"
description: "generated HO (seed 1001, index 96): HO colregs CPA 204.3 m at 548 s"
duration_s: 790
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 109.25126, speed_mps: 5.21}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.21}
    - {north_m: -2016.48201, east_m: 5773.90969, speed_mps: 5.21}
vessels:
  - name: "HO 1"
    length_m: 34.1
    width_m: 8.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1742.778509, east_m: 4791.915953, course_deg: 285.702201, speed_mps: 4.09591}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
