# Converted by pelorus_scenario_convert from imazu02.yaml
schema: pelorus.scenario/1
name: "imazu02"
description: "Imazu (1987) problem 2, from NTNU colav-simulator scenarios/imazu_cases/imazu02.yaml (commit af85408), open water"
duration_s: 1000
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
    start: {north_m: 7060, east_m: 7000, course_deg: 270, speed_mps: 10}
    behaviour:
      type: waypoints
      waypoints:
        - {north_m: 7060, east_m: 7000, speed_mps: 10}
        - {north_m: 7060, east_m: -5000, speed_mps: 10}
