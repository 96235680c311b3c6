schema: pelorus.scenario/1
name: "ho_260"
description: "generated HO (seed 3003, index 260): HO colregs CPA 216.5 m at 621 s"
duration_s: 870
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 221.8875, speed_mps: 7.41}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.41}
    - {north_m: -6288.206871, east_m: -5639.609494, speed_mps: 7.41}
vessels:
  - name: "HO 1"
    length_m: 11.5
    width_m: 3.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4480.81247, east_m: -4250.597326, course_deg: 40.293031, speed_mps: 2.53781}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
