# Kufoalor et al. (ECC 2019), Fig. 4: non-cooperating obstacles head-on and
# crossing from port. The ASV sails north at its 10 kn reference speed;
# Munkholmen II (~6 kn, ~3 m/s) comes head-on from the north and OSD I (~5 kn,
# ~2.5 m/s) crosses east-bound from port. Neither follows COLREGs: Munkholmen
# II does not turn to starboard in the head-on and OSD I does not give way
# although the ASV is on its starboard side.
# Geometry: without any manoeuvre Munkholmen II would pass 30 m and OSD I 0 m
# from the ASV (< d_safe = 185.2 m); both start > 1852 m away.
schema: pelorus.scenario/1
name: fig4_noncooperating_headon_crossing_port
description: "Paper Fig. 4: non-cooperating head-on (Munkholmen II) + crossing from port (OSD I)"
duration_s: 1000
origin: {lat_deg: 63.4600, lon_deg: 10.3700}
own_ship:
  name: Telemetron
  vessel: ../../configs/vessels/telemetron.yaml
  length_m: 8.0
  width_m: 3.0
  start: {north_m: 0, east_m: 0, course_deg: 0, speed_kn: 10}
  waypoints:
    - {north_m: 0, east_m: 0, speed_kn: 10}
    - {north_m: 5000, east_m: 0, speed_kn: 10}
vessels:
  - name: Munkholmen II
    length_m: 14.0
    width_m: 6.0
    vessel: ../../configs/vessels/munkholmen2.yaml
    # Meets the ASV after 450 s: 450 s * (5.144 + 3.0) m/s = 3665 m.
    start: {north_m: 3665, east_m: -30, course_deg: 180, speed_mps: 3.0}
    behaviour:
      type: non_cooperating
      waypoints:
        - {north_m: -2000, east_m: -30, speed_mps: 3.0}
  - name: Ocean Space Drone I
    length_m: 12.0
    width_m: 3.0
    vessel: ../../configs/vessels/osd1.yaml
    # Crosses the ASV's path where the ASV is after 600 s (3087 m north).
    start: {north_m: 3087, east_m: -1500, course_deg: 90, speed_mps: 2.5}
    behaviour:
      type: non_cooperating
      waypoints:
        - {north_m: 3087, east_m: 2500, speed_mps: 2.5}
environment:
  nav_noise: {position_m: 0.1, heading_deg: 0.1, speed_mps: 0.02, yaw_rate_degps: 0.05, course_deg: 0.2}
