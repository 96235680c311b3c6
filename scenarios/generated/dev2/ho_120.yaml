schema: pelorus.scenario/1
name: "ho_120"
description: "generated HO (seed 3003, index 120): HO colregs CPA 146.3 m at 648 s"
duration_s: 890
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 131.706764, speed_mps: 3.24}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.24}
    - {north_m: -3249.149388, east_m: 3645.898684, speed_mps: 3.24}
vessels:
  - name: "HO 1"
    length_m: 12.4
    width_m: 3.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3870.221395, east_m: 2463.977353, course_deg: 336.948654, speed_mps: 4.009756}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
