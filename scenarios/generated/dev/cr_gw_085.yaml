schema: pelorus.scenario/1
name: "cr_gw_085"
description: "generated CR_GW (seed 1001, index 85): CR_GW colregs CPA 261.5 m at 516 s"
duration_s: 760
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 310.450689, speed_mps: 5.6}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.6}
    - {north_m: 4058.851365, east_m: -4760.594669, speed_mps: 5.6}
vessels:
  - name: "CR_GW 1"
    length_m: 28.7
    width_m: 6.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 6578.048614, east_m: -2039.032826, course_deg: 178.927201, speed_mps: 8.946246}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
