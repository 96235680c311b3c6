schema: pelorus.scenario/1
name: "cr_gw_039"
description: "generated CR_GW (seed 3003, index 39): CR_GW colregs CPA 45.7 m at 823 s"
duration_s: 1070
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 183.397658, speed_mps: 6.65}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.65}
    - {north_m: -9099.477239, east_m: -540.235351, speed_mps: 6.65}
vessels:
  - name: "CR_GW 1"
    length_m: 35.6
    width_m: 8.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2090.641231, east_m: -4916.578759, course_deg: 126.056798, speed_mps: 6.875564}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
