schema: pelorus.scenario/1
name: "cr_gw_025"
description: "generated CR_GW (seed 1001, index 25): CR_GW colregs CPA 63.1 m at 616 s"
duration_s: 860
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 349.924292, speed_mps: 4.52}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.52}
    - {north_m: 5796.404325, east_m: -1029.961524, speed_mps: 4.52}
vessels:
  - name: "CR_GW 1"
    length_m: 21.4
    width_m: 6.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 5676.183779, east_m: 3039.657532, course_deg: 230.981738, speed_mps: 7.480918}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
