# Converted by pelorus_scenario_convert from imazu17.yaml
schema: pelorus.scenario/1
name: "imazu17"
description: "Imazu (1987) problem 17, from NTNU colav-simulator scenarios/imazu_cases/imazu17.yaml (commit af85408), open water"
duration_s: 1000
origin: {lat_deg: 63.464641179, lon_deg: 10.483267912}  # UTM zone 33N north 7045300 east 275000
own_ship:
  name: "own ship"
  vessel: "../../configs/vessels/telemetron.yaml"
  length_m: 8.45
  width_m: 2.71
  start: {north_m: 0, east_m: 0, course_deg: 0, speed_mps: 10}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 10}
    - {north_m: 14700, east_m: 0, speed_mps: 10}
vessels:
  - name: "ship 1"
    length_m: 8.45
    width_m: 2.71
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2200, east_m: 5000, course_deg: 320, speed_mps: 10}
    behaviour:
      type: waypoints
      waypoints:
        - {north_m: 2200, east_m: 5000, speed_mps: 10}
        - {north_m: 10700, east_m: -5500, speed_mps: 10}
  - name: "ship 2"
    length_m: 8.45
    width_m: 2.71
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1700, east_m: 0, course_deg: 0, speed_mps: 5}
    behaviour:
      type: waypoints
      waypoints:
        - {north_m: 1700, east_m: 0, speed_mps: 5}
        - {north_m: 8700, east_m: 0, speed_mps: 5}
  - name: "ship 3"
    length_m: 8.45
    width_m: 2.71
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 350, east_m: -2750, course_deg: 45, speed_mps: 10}
    behaviour:
      type: waypoints
      waypoints:
        - {north_m: 350, east_m: -2750, speed_mps: 10}
        - {north_m: 12200, east_m: 2400, speed_mps: 10}
