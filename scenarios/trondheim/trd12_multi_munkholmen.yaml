schema: pelorus.scenario/1
name: trd12_multi_munkholmen
description: "Three vessels at Munkholmen: own ship south past the island (to starboard); Munkholmen II head-on, a ferry crossing from port, Ocean Space Drone I crossing from starboard (all non-cooperating)."
duration_s: 700
origin: {lat_deg: 63.4511, lon_deg: 10.3828}   # Munkholmen (the paper's field area)

own_ship:
  name: Telemetron
  vessel: ../../configs/vessels/telemetron.yaml
  length_m: 8.0
  width_m: 3.0
  waypoints:
    - {north_m: 1800, east_m: 300, speed_mps: 5}
    - {north_m: -400, east_m: 300}
    - {north_m: -1200, east_m: -200}

vessels:
  - name: Munkholmen II
    length_m: 14
    width_m: 6
    start: {north_m: -1000, east_m: 360, course_deg: 0.0, speed_mps: 3}
    behaviour:
      type: non_cooperating
      waypoints:
        - {north_m: 2400, east_m: 360, speed_mps: 3}
  - name: Ocean Space Drone I
    length_m: 12
    width_m: 3
    start: {north_m: -250, east_m: -700, course_deg: 90.0, speed_mps: 2.5}
    behaviour:
      type: non_cooperating
      waypoints:
        - {north_m: -250, east_m: 1800, speed_mps: 2.5}
        - {north_m: 900, east_m: 2400, speed_mps: 2.5}
  - name: Harbour ferry
    length_m: 24
    width_m: 8
    start: {north_m: 700, east_m: 2500, course_deg: 249.3, speed_mps: 6}
    behaviour:
      type: non_cooperating
      waypoints:
        - {north_m: -131, east_m: 300, speed_mps: 6}
        - {north_m: -400, east_m: -1200, speed_mps: 6}
        - {north_m: 0, east_m: -2500, speed_mps: 6}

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
