schema: pelorus.scenario/1
name: "cr_gw_085"
description: "generated CR_GW (seed 2002, index 85): CR_GW colregs CPA 199.2 m at 522 s"
duration_s: 770
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 238.106136, speed_mps: 7.82}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.82}
    - {north_m: -4238.085898, east_m: -6810.395428, speed_mps: 7.82}
vessels:
  - name: "CR_GW 1"
    length_m: 35.1
    width_m: 9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 508.85412, east_m: -7082.099154, course_deg: 124.207853, speed_mps: 8.405663}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
