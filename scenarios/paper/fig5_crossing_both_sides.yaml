# Kufoalor et al. (ECC 2019), Fig. 5: obstacle vessels crossing from both port
# and starboard. The ASV's path runs west to east at its 10 kn reference.
# Munkholmen II travels south, crossing from port; after a while it turns to
# starboard (taking partial responsibility) and later returns to its original
# course, the trap of the run: a wrong reaction of the ASV to the starboard
# turn leads to a close-quarters situation when Munkholmen II comes back.
# Ocean Space Drone I keeps course and speed, crossing north-bound from
# starboard (the ASV must give way to it).
# Geometry (kinematic check in plugins/sim_world/test): with its scheduled
# manoeuvres but no own-ship avoidance Munkholmen II passes ~45 m from the ASV
# and OSD I ~15 m (< d_safe = 185.2 m); both start > 1852 m away.
schema: pelorus.scenario/1
name: fig5_crossing_both_sides
description: "Paper Fig. 5: crossing from port (Munkholmen II, turns to starboard and returns) and from starboard (OSD I, stands on)"
duration_s: 1000
origin: {lat_deg: 63.4600, lon_deg: 10.3700}
own_ship:
  name: Telemetron
  vessel: ../../configs/vessels/telemetron.yaml
  length_m: 8.0
  width_m: 3.0
  start: {north_m: 0, east_m: 0, course_deg: 90, speed_kn: 10}
  waypoints:
    - {north_m: 0, east_m: 0, speed_kn: 10}
    - {north_m: 0, east_m: 5000, speed_kn: 10}
vessels:
  - name: Munkholmen II
    length_m: 14.0
    width_m: 6.0
    vessel: ../../configs/vessels/munkholmen2.yaml
    start: {north_m: 1500, east_m: 2950, course_deg: 180, speed_mps: 3.0}
    behaviour:
      type: scheduled
      manoeuvres:
        - {t_s: 200, course_deg: 225}   # starboard turn
        - {t_s: 330, course_deg: 180}   # back to the intended course
  - name: Ocean Space Drone I
    length_m: 12.0
    width_m: 3.0
    vessel: ../../configs/vessels/osd1.yaml
    # Crosses the ASV's path where the ASV is after 600 s (3087 m east), 30 m off.
    start: {north_m: -1500, east_m: 3117, course_deg: 0, speed_mps: 2.5}
    behaviour:
      type: constant_velocity
environment:
  nav_noise: {position_m: 0.1, heading_deg: 0.1, speed_mps: 0.02, yaw_rate_degps: 0.05, course_deg: 0.2}
