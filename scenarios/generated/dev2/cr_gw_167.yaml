schema: pelorus.scenario/1
name: "cr_gw_167"
description: "generated CR_GW (seed 3003, index 167): CR_GW colregs CPA 28.3 m at 768 s"
duration_s: 1010
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 169.330939, speed_mps: 5.04}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.04}
    - {north_m: -6967.82763, east_m: 1312.688188, speed_mps: 5.04}
vessels:
  - name: "CR_GW 1"
    length_m: 9.5
    width_m: 2.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2487.127118, east_m: -3536.255764, course_deg: 106.986365, speed_mps: 5.767246}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
