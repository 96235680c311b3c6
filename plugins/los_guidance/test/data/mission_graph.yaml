# Closed loop own ship + simulator + LOS guidance + PD autopilot, no collision
# avoidance (los_guidance_tests, los_guidance_Host.*).
schema: pelorus.graph/1
name: los_mission
vars:
  scenario: !path square_mission.yaml
  vessel: !path ../../../../configs/vessels/telemetron.yaml
clock: {mode: sim, seed: 1}
nodes:
  sim:
    plugin: org.pelorus.sim_world
    rate_hz: 10
    params: {scenario: "${scenario}", dt: 0.05}
  guidance:
    plugin: org.pelorus.los_guidance
    trigger: nav
    params: {scenario: "${scenario}"}
  autopilot:
    plugin: org.pelorus.autopilot_pd
    trigger: nav
    params: {vessel: "${vessel}"}
connections:
  - {from: sim.nav, to: guidance.nav}
  - {from: sim.nav, to: autopilot.nav}
  - {from: guidance.guidance, to: autopilot.guidance}
  - {from: autopilot.actuator, to: sim.actuator, delay: true}
