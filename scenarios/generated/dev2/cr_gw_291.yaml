schema: pelorus.scenario/1
name: "cr_gw_291"
description: "generated CR_GW (seed 3003, index 291): CR_GW colregs CPA 32.3 m at 751 s"
duration_s: 1000
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 154.331761, speed_mps: 4.9}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.9}
    - {north_m: -6219.089191, east_m: 2988.800703, speed_mps: 4.9}
vessels:
  - name: "CR_GW 1"
    length_m: 9.5
    width_m: 2.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4607.314143, east_m: 1025.740067, course_deg: 24.882528, speed_mps: 1.900234}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
