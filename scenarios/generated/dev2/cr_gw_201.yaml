schema: pelorus.scenario/1
name: "cr_gw_201"
description: "generated CR_GW (seed 3003, index 201): CR_GW colregs CPA 239.1 m at 589 s"
duration_s: 830
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 8.952109, speed_mps: 5.27}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.27}
    - {north_m: 6296.455503, east_m: 991.866374, speed_mps: 5.27}
vessels:
  - name: "CR_GW 1"
    length_m: 30.3
    width_m: 6.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3928.807968, east_m: 1225.151796, course_deg: 231.158449, speed_mps: 2.104706}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
