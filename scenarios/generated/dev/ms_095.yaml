schema: pelorus.scenario/1
name: "ms_095"
description: "generated MS (seed 1001, index 95): CR_SO wrong_way CPA 228.4 m at 688 s; OT_en colregs CPA 173.4 m at 1312 s; CR_SO colregs CPA 25.9 m at 692 s"
duration_s: 1560
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 274.67, speed_mps: 4.37}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.37}
    - {north_m: 717.866897, east_m: -8787.928252, speed_mps: 4.37}
vessels:
  - name: "CR_SO 1"
    length_m: 15.5
    width_m: 3.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3926.298681, east_m: -4671.201049, course_deg: 24.465797, speed_mps: 6.37472}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: true
  - name: "OT_en 2"
    length_m: 26.2
    width_m: 7.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -632.277233, east_m: 6477.902837, course_deg: 275.962416, speed_mps: 9.325361}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "CR_SO 3"
    length_m: 17.3
    width_m: 4.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1377.213459, east_m: -2539.613673, course_deg: 343.477491, speed_mps: 2.480265}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
