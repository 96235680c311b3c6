schema: pelorus.scenario/1
name: "cr_gw_211"
description: "generated CR_GW (seed 2002, index 211): CR_GW colregs CPA 27.5 m at 466 s"
duration_s: 710
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 153.702783, speed_mps: 5.43}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.43}
    - {north_m: -5249.32298, east_m: 2594.059818, speed_mps: 5.43}
vessels:
  - name: "CR_GW 1"
    length_m: 7.4
    width_m: 2.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -5480.897348, east_m: -118.89528, course_deg: 21.519447, speed_mps: 7.414911}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
