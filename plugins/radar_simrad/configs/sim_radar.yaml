# A scenario's vessels through the spoke-level 4G simulator and the plot extractor, side by side
# with the fast plot-level model (needs the sim_world plugin).
#   pelorus run plugins/radar_simrad/configs/sim_radar.yaml --duration 60
schema: pelorus.graph/1
name: radar_sim_plots
vars:
  scenario: !path ../../../scenarios/paper/fig4_noncooperating_headon_crossing_port.yaml
clock: {mode: sim, seed: 1}
nodes:
  sim:
    plugin: org.pelorus.sim_world
    rate_hz: 10
    params: {scenario: "${scenario}", stop_at_end: true}
  radar_sim:
    plugin: org.pelorus.radar_simrad.simulator
    rate_hz: 20
    params: {scenario: "${scenario}", range_m: 5655, sea_state: 2}
  plots:
    plugin: org.pelorus.radar_simrad.plot_extractor
    trigger: spokes
    params: {scenario: "${scenario}"}
  plot_sim:
    plugin: org.pelorus.radar_simrad.plot_simulator
    rate_hz: 10
connections:
  - {from: sim.nav, to: radar_sim.nav}
  - {from: sim.truth, to: radar_sim.truth}
  - {from: radar_sim.spokes, to: plots.spokes}
  - {from: sim.nav, to: plots.nav}
  - {from: sim.nav, to: plot_sim.nav}
  - {from: sim.truth, to: plot_sim.truth}
