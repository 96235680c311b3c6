# End-to-end test mission (los_guidance_tests, los_guidance_Host.*): three legs with
# 90 deg turns at 5 m/s in open water, Seapath-like navigation noise, one
# constant-velocity vessel far off the route so ground truth has two entries.
schema: pelorus.scenario/1
name: square_mission
duration_s: 900
own_ship:
  name: Telemetron
  vessel: ../../../../configs/vessels/telemetron.yaml
  length_m: 8
  width_m: 3
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5}
    - {north_m: 1200, east_m: 0}
    - {north_m: 1200, east_m: 1200}
    - {north_m: 0, east_m: 1200}
vessels:
  - name: bystander
    length_m: 10
    width_m: 3
    start: {north_m: -3000, east_m: -3000, course_deg: 270, speed_mps: 2}
    behaviour: {type: constant_velocity}
environment:
  nav_noise: {position_m: 0.1, heading_deg: 0.1}
