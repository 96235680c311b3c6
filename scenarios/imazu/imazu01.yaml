# Converted by pelorus_scenario_convert from imazu01.yaml
schema: pelorus.scenario/1
name: "imazu01"
description: "Imazu (1987) problem 1, from NTNU colav-simulator scenarios/imazu_cases/imazu01.yaml (commit af85408), open water"
duration_s: 700
origin: {lat_deg: 63.461420324, lon_deg: 10.483776690}  # UTM zone 33N north 7044940 east 275000
own_ship:
  name: "own ship"
  vessel: "../../configs/vessels/telemetron.yaml"
  length_m: 8.45
  width_m: 2.71
  start: {north_m: 0, east_m: 0, course_deg: 0, speed_mps: 10}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 10}
    - {north_m: 15060, east_m: 0, speed_mps: 10}
vessels:
  - name: "ship 1"
    length_m: 8.45
    width_m: 2.71
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 13060, east_m: 0, course_deg: 180, speed_mps: 10}
    behaviour:
      type: waypoints
      waypoints:
        - {north_m: 13060, east_m: 0, speed_mps: 10}
        - {north_m: -940, east_m: 0, speed_mps: 10}
