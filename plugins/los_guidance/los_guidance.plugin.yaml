# Human-readable mirror of the compiled descriptor (src/los_guidance_plugin.cpp).
id: org.pelorus.los_guidance
kind: guidance
name: LOS guidance
version: 0.1.0
library: pelorus_los_guidance.so
inputs:
  - {name: nav, schema: pelorus.msg.NavState/1, required: true, description: "own-ship position (latest kept)"}
outputs:
  - {name: guidance, schema: pelorus.msg.GuidanceReference/1, description: "chi_d, u_d, cross-track (+ = starboard of path), along-track, leg, finished"}
params:
  scenario: {type: path, default: "", description: "take the own ship's waypoints and speeds from this scenario"}
  waypoints: {type: yaml, default: null, description: "list of {north, east, speed} [m, m, m/s] when no scenario is given"}
  lookahead_m: {type: double, default: 145.0, unit: m, range: [1, 100000], description: "LOS lookahead distance"}
  switch_radius_m: {type: double, default: 20.0, unit: m, range: [0, 100000], description: "waypoint acceptance radius"}
  switch_on_pass: {type: bool, default: true, description: "also switch once past the waypoint along the track"}
  max_speed_mps: {type: double, default: 0.0, unit: m/s, range: [0, 1000], description: "clamp mission speeds (0 = off)"}
scheduling: "trigger: nav, or periodic"
