schema: pelorus.scenario/1
name: "ot_en_136"
description: "generated OT_en (seed 2002, index 136): OT_en colregs CPA 247.9 m at 418 s"
duration_s: 660
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 132.316959, speed_mps: 5.78}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.78}
    - {north_m: -3914.706024, east_m: 4299.648333, speed_mps: 5.78}
vessels:
  - name: "OT_en 1"
    length_m: 21.4
    width_m: 6.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 811.563333, east_m: -2151.296045, course_deg: 118.795357, speed_mps: 10.91567}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
