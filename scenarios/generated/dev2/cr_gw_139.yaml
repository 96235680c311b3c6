schema: pelorus.scenario/1
name: "cr_gw_139"
description: "generated CR_GW (seed 3003, index 139): CR_GW colregs CPA 243.2 m at 690 s"
duration_s: 940
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 132.542043, speed_mps: 5.81}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.81}
    - {north_m: -5044.884096, east_m: 5497.420706, speed_mps: 5.81}
vessels:
  - name: "CR_GW 1"
    length_m: 26.6
    width_m: 5.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4298.40596, east_m: -1823.727643, course_deg: 73.498662, speed_mps: 7.550461}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
