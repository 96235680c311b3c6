schema: pelorus.scenario/1
name: trd01_headon_lade_shore
description: "Head-on on the west side of the Lade peninsula: own ship north-east about 350 m off the shore, which is on its starboard side; Munkholmen II head-on, non-cooperating."
duration_s: 600
origin: {lat_deg: 63.4511, lon_deg: 10.3828}   # Munkholmen (the paper's field area)

own_ship:
  name: Telemetron
  vessel: ../../configs/vessels/telemetron.yaml
  length_m: 8.0
  width_m: 3.0
  waypoints:
    - {north_m: -300, east_m: 1500, speed_mps: 5}
    - {north_m: 250, east_m: 2350}
    - {north_m: 1000, east_m: 2900}
    - {north_m: 1900, east_m: 3500}
    - {north_m: 2600, east_m: 4300}

vessels:
  - name: Munkholmen II
    length_m: 14
    width_m: 6
    start: {north_m: 1900, east_m: 3500, course_deg: 213.7, speed_mps: 3}
    behaviour:
      type: non_cooperating
      waypoints:
        - {north_m: 1000, east_m: 2900, speed_mps: 3}
        - {north_m: 250, east_m: 2350, speed_mps: 3}
        - {north_m: -300, east_m: 1500, speed_mps: 3}
        - {north_m: -300, east_m: -1500, speed_mps: 3}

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
