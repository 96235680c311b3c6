schema: pelorus.scenario/1
name: "cr_so_002"
description: "generated CR_SO (seed 1001, index 2): CR_SO colregs CPA 178.3 m at 721 s"
duration_s: 970
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 73.638, speed_mps: 4.71}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.71}
    - {north_m: 1850.43666, east_m: 6302.674342, speed_mps: 4.71}
vessels:
  - name: "CR_SO 1"
    length_m: 7.2
    width_m: 1.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3629.27779, east_m: -441.366183, course_deg: 124.296393, speed_mps: 6.506572}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
