schema: pelorus.scenario/1
name: "ms_275"
description: "generated MS (seed 2002, index 275): OT_en colregs CPA 104.3 m at 1217 s; OT_ing colregs CPA 81.1 m at 1052 s; HO colregs CPA 237 m at 554 s; CR_GW colregs CPA 135.1 m at 378 s"
duration_s: 1460
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 65.354629, speed_mps: 4.39}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.39}
    - {north_m: 3506.725344, east_m: 7643.355659, speed_mps: 4.39}
vessels:
  - name: "OT_en 1"
    length_m: 27
    width_m: 6.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 92.906114, east_m: -7520.085786, course_deg: 80.682266, speed_mps: 10.305343}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "OT_ing 2"
    length_m: 29.2
    width_m: 6.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 647.693159, east_m: 3554.358454, course_deg: 24.898332, speed_mps: 1.423381}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "HO 3"
    length_m: 7.6
    width_m: 2.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2779.190959, east_m: 4567.195512, course_deg: 237.782992, speed_mps: 5.280257}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "CR_GW 4"
    length_m: 15.8
    width_m: 3.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -236.458625, east_m: 2428.567947, course_deg: 319.764784, speed_mps: 3.679472}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
