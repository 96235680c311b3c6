schema: pelorus.scenario/1
name: "cr_gw_007"
description: "generated CR_GW (seed 2002, index 7): CR_GW colregs CPA 40 m at 784 s"
duration_s: 1030
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 338.923392, speed_mps: 3.81}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.81}
    - {north_m: 5527.966901, east_m: -2130.472348, speed_mps: 3.81}
vessels:
  - name: "CR_GW 1"
    length_m: 26.7
    width_m: 5.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4365.788272, east_m: 1885.280917, course_deg: 242.456097, speed_mps: 4.310073}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
