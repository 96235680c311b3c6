schema: pelorus.scenario/1
name: "cr_gw_139"
description: "generated CR_GW (seed 2002, index 139): CR_GW colregs CPA 109.8 m at 397 s"
duration_s: 640
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 38.270081, speed_mps: 6.46}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.46}
    - {north_m: 4816.11686, east_m: 3799.458087, speed_mps: 6.46}
vessels:
  - name: "CR_GW 1"
    length_m: 32.8
    width_m: 10.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1308.671108, east_m: 4292.564002, course_deg: 282.695692, speed_mps: 6.889073}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
