schema: pelorus.scenario/1
name: trd03_crossing_brattora
description: "Crossing give-way: own ship east across the harbour basin 350 m north of the Brattøra quays; Munkholmen II leaves the basin northbound from starboard (non-cooperating); a starboard turn heads for the quays."
duration_s: 600
origin: {lat_deg: 63.4511, lon_deg: 10.3828}   # Munkholmen (the paper's field area)

own_ship:
  name: Telemetron
  vessel: ../../configs/vessels/telemetron.yaml
  length_m: 8.0
  width_m: 3.0
  waypoints:
    - {north_m: -350, east_m: -1035, speed_mps: 5}
    - {north_m: -350, east_m: 1300}
    - {north_m: 700, east_m: 2300}
    - {north_m: 1500, east_m: 3200}

vessels:
  - name: Munkholmen II
    length_m: 14
    width_m: 6
    start: {north_m: -950, east_m: 800, course_deg: 3.8, speed_mps: 2}
    behaviour:
      type: non_cooperating
      waypoints:
        - {north_m: -350, east_m: 840, speed_mps: 2}
        - {north_m: 2400, east_m: 840, speed_mps: 2}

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
