schema: pelorus.scenario/1
name: trd09_harbour_approach
description: "Harbour approach: own ship from the fjord east of Munkholmen into the Brattøra basin, slowing down; a ferry departs head-on (colregs) and Ocean Space Drone I crosses from port, westbound (non-cooperating)."
duration_s: 700
origin: {lat_deg: 63.4511, lon_deg: 10.3828}   # Munkholmen (the paper's field area)

own_ship:
  name: Telemetron
  vessel: ../../configs/vessels/telemetron.yaml
  length_m: 8.0
  width_m: 3.0
  waypoints:
    - {north_m: 2000, east_m: -300, speed_mps: 5}
    - {north_m: 300, east_m: 400}
    - {north_m: -600, east_m: 800, speed_mps: 3}
    - {north_m: -950, east_m: 840, speed_mps: 2}

vessels:
  - name: Harbour ferry
    length_m: 24
    width_m: 8
    start: {north_m: -900, east_m: 800, course_deg: 357.1, speed_mps: 3}
    behaviour:
      type: colregs
      waypoints:
        - {north_m: -500, east_m: 780, speed_mps: 3}
        - {north_m: 600, east_m: 380, speed_mps: 3}
        - {north_m: 2200, east_m: -300, speed_mps: 3}
  - name: Ocean Space Drone I
    length_m: 12
    width_m: 3
    start: {north_m: -300, east_m: 1740, course_deg: 270.0, speed_mps: 2}
    behaviour:
      type: non_cooperating
      waypoints:
        - {north_m: -300, east_m: -1500, speed_mps: 2}
        - {north_m: 300, east_m: -2800, speed_mps: 2}

areas:
  # Munkholmen is not in the chart data below: an approximate outline of the island
  # (about 200 m east-west, 120 m north-south, centred on the scenario origin).
  - name: Munkholmen
    type: land
    points: [[60, 0], [42, 71], [0, 100], [-42, 71], [-60, 0], [-42, -71], [0, -100], [42, -71]]

land_files:
  # Trondheim harbour and city shore (PSB-MPC grounding-hazard polygons, UTM 32), cut to the
  # field area and simplified to 2 m (the file digitises the coast at ~1 m spacing).
  - path: ../../data/trondheim-land/piren_frame_psbmpc_polygons_trd.csv
    format: psbmpc_csv
    utm_zone: 32
    clip: {north_m: [-2600, 2400], east_m: [-4600, 5000]}
    simplify_m: 2
