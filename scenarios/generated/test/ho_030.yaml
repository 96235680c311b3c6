schema: pelorus.scenario/1
name: "ho_030"
description: "generated HO (seed 2002, index 30): HO colregs CPA 277.6 m at 590 s"
duration_s: 830
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 75.237417, speed_mps: 7.79}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.79}
    - {north_m: 2157.181622, east_m: 8186.247244, speed_mps: 7.79}
vessels:
  - name: "HO 1"
    length_m: 16.2
    width_m: 3.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2756.146537, east_m: 6920.765308, course_deg: 242.76336, speed_mps: 4.908193}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
