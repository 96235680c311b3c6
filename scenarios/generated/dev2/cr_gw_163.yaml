schema: pelorus.scenario/1
name: "cr_gw_163"
description: "generated CR_GW (seed 3003, index 163): CR_GW colregs CPA 248.8 m at 894 s"
duration_s: 1140
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 251.420787, speed_mps: 3.42}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.42}
    - {north_m: -1879.448739, east_m: -5591.378531, speed_mps: 3.42}
vessels:
  - name: "CR_GW 1"
    length_m: 6.5
    width_m: 2.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 922.525905, east_m: -2545.933812, course_deg: 192.217615, speed_mps: 2.427783}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
