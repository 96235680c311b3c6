schema: pelorus.scenario/1
name: "cr_gw_259"
description: "generated CR_GW (seed 3003, index 259): CR_GW colregs CPA 177.8 m at 641 s"
duration_s: 890
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 186.070403, speed_mps: 3.27}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.27}
    - {north_m: -4882.766491, east_m: -519.266297, speed_mps: 3.27}
vessels:
  - name: "CR_GW 1"
    length_m: 32.4
    width_m: 6.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3606.926973, east_m: -1481.448778, course_deg: 44.478653, speed_mps: 3.163036}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
