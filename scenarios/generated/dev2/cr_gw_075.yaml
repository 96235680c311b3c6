schema: pelorus.scenario/1
name: "cr_gw_075"
description: "generated CR_GW (seed 3003, index 75): CR_GW colregs CPA 143.3 m at 401 s"
duration_s: 650
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 133.284609, speed_mps: 6.5}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.5}
    - {north_m: -4268.002137, east_m: 4531.532054, speed_mps: 6.5}
vessels:
  - name: "CR_GW 1"
    length_m: 7.1
    width_m: 1.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -5163.934472, east_m: 474.600058, course_deg: 24.845948, speed_mps: 9.294729}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
