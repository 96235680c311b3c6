schema: pelorus.scenario/1
name: "cr_gw_063"
description: "generated CR_GW (seed 3003, index 63): CR_GW colregs CPA 190.4 m at 844 s"
duration_s: 1090
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 199.284345, speed_mps: 3.84}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.84}
    - {north_m: -5838.533547, east_m: -2042.834644, speed_mps: 3.84}
vessels:
  - name: "CR_GW 1"
    length_m: 32.9
    width_m: 10.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -424.164581, east_m: -2307.020155, course_deg: 156.006441, speed_mps: 3.662791}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
