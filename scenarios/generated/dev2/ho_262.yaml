schema: pelorus.scenario/1
name: "ho_262"
description: "generated HO (seed 3003, index 262): HO colregs CPA 154 m at 524 s"
duration_s: 770
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 35.005042, speed_mps: 4.13}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.13}
    - {north_m: 4243.028039, east_m: 2971.556674, speed_mps: 4.13}
vessels:
  - name: "HO 1"
    length_m: 11.8
    width_m: 3.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3632.321627, east_m: 1537.575153, course_deg: 184.569607, speed_mps: 3.670271}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
