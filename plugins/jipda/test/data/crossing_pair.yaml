# Two vessels crossing each other at a shallow angle (20 deg) 1.0-1.5 km ahead of the own ship,
# 200 m apart at the start and closing at 1.7 m/s: for about two minutes both are inside each
# other's gate (the realistic world's plot error is 20 m / 2.3 deg, i.e. ~60 m cross-range at
# 1.5 km). The case joint association is for (plugins/jipda/README.md):
#   pelorus eval plugins/jipda/test/data/crossing_pair.yaml --seeds 3 --set vars.tracker=jipda ...
schema: pelorus.scenario/1
name: "jipda_crossing_pair"
description: "Two vessels crossing each other at 20 deg ahead of the own ship: close-target tracking"
duration_s: 400
origin: {lat_deg: 63.44, lon_deg: 10.40}
own_ship:
  name: "own ship"
  vessel: "../../../../configs/vessels/telemetron.yaml"
  length_m: 8.45
  width_m: 2.71
  start: {north_m: 0, east_m: 0, course_deg: 0, speed_mps: 3}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3}
    - {north_m: 5000, east_m: 0, speed_mps: 3}
vessels:
  - name: "ship A"
    length_m: 8.45
    width_m: 2.71
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1500, east_m: -1500, course_deg: 80, speed_mps: 5}
    behaviour:
      type: waypoints
      waypoints:
        - {north_m: 1500, east_m: -1500, speed_mps: 5}
        - {north_m: 1847, east_m: 470, speed_mps: 5}
  - name: "ship B"
    length_m: 8.45
    width_m: 2.71
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1700, east_m: -1500, course_deg: 100, speed_mps: 5}
    behaviour:
      type: waypoints
      waypoints:
        - {north_m: 1700, east_m: -1500, speed_mps: 5}
        - {north_m: 1353, east_m: 470, speed_mps: 5}
