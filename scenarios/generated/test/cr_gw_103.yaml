schema: pelorus.scenario/1
name: "cr_gw_103"
description: "generated CR_GW (seed 2002, index 103): CR_GW colregs CPA 136.3 m at 825 s"
duration_s: 1070
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 243.966927, speed_mps: 3.55}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.55}
    - {north_m: -2544.903019, east_m: -5210.18914, speed_mps: 3.55}
vessels:
  - name: "CR_GW 1"
    length_m: 23.2
    width_m: 5.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1163.296198, east_m: -2832.639286, course_deg: 173.914952, speed_mps: 2.828737}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
