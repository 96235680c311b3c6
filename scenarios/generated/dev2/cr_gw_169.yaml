schema: pelorus.scenario/1
name: "cr_gw_169"
description: "generated CR_GW (seed 3003, index 169): CR_GW colregs CPA 176.7 m at 573 s"
duration_s: 820
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 344.71259, speed_mps: 5.75}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.75}
    - {north_m: 6477.392263, east_m: -1770.484247, speed_mps: 5.75}
vessels:
  - name: "CR_GW 1"
    length_m: 27.8
    width_m: 9.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 5061.867981, east_m: 2577.828337, course_deg: 243.466146, speed_mps: 7.024526}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
