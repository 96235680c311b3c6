schema: pelorus.scenario/1
name: "cr_gw_137"
description: "generated CR_GW (seed 3003, index 137): CR_GW colregs CPA 158.6 m at 444 s"
duration_s: 690
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 218.941482, speed_mps: 6.53}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.53}
    - {north_m: -5060.057375, east_m: -4089.003773, speed_mps: 6.53}
vessels:
  - name: "CR_GW 1"
    length_m: 23.3
    width_m: 7.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 35.596753, east_m: -4378.445018, course_deg: 129.831139, speed_mps: 7.496619}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
