# Pelorus default graph: the paper's full chain on the Telemetron-class own ship.
#
#   sim_world --truth--> radar simulator --spokes--> plot extraction --plots--> IPDA
#   --tracks--> obstacle manager --obstacles--> SB-MPC --colav--> autopilot_pd <--guidance-- LOS
#   autopilot_pd --actuator--> sim_world (delayed one tick: the physical feedback loop)
#
# Scenario: the paper's Fig. 4 run (non-cooperating head-on + crossing from port).
# Swap perception with one line: `perception: truth` (configs/ground-truth.yaml) feeds
# the simulator's ground truth straight to the obstacle manager; `perception: plots`
# (configs/plots.yaml) replaces the spoke-level radar by the fast plot-level model.
schema: pelorus.graph/1
name: default
vars:
  scenario: ../scenarios/paper/fig4_noncooperating_headon_crossing_port.yaml
  vessel: vessels/telemetron.yaml
  perception: radar          # radar | plots | truth
clock: {mode: sim, seed: 1}
# Raw radar video is ~0.8 GB per run; keep it out of the recording unless asked
# for (`--set` cannot clear a list: record it with an overlay without this key).
record_exclude: [/radar_sim/spokes]

nodes:
  sim:
    plugin: org.pelorus.sim_world
    rate_hz: 10
    params: {scenario: "${scenario}", dt: 0.05, default_own_vessel: "${vessel}"}
  guidance:
    plugin: org.pelorus.los_guidance
    trigger: nav
    params: {scenario: "${scenario}"}
  autopilot:
    plugin: org.pelorus.autopilot_pd
    trigger: nav
    params: {vessel: "${vessel}"}

  # ---- perception: spoke-level radar (Simrad Broadband 4G) + plot extraction + IPDA
  radar_sim:
    plugin: org.pelorus.radar_simrad.simulator
    enabled: "${perception} == radar"
    rate_hz: 20
    params: {scenario: "${scenario}"}
  plots:
    plugin: org.pelorus.radar_simrad.plot_extractor
    enabled: "${perception} == radar"
    trigger: spokes
  plot_sim:
    plugin: org.pelorus.radar_simrad.plot_simulator
    enabled: "${perception} == plots"
    rate_hz: 10
  tracker:
    plugin: org.pelorus.ipda
    enabled: "${perception} != truth"
    trigger: plots
    # One set for the simulated Simrad 4G (spoke and plot models): configs/tracking/simrad4g-sim.yaml
    # Noise from each plot (the radar's error model), P_D estimated on line, a polar clutter map
    # around the antenna (sea clutter) above the clutter_density floor.
    params: {clutter_density: 1.0e-6, init_exclusion_probability: 0.999999, use_plot_sigmas: true,
             detection_probability_online: true, visibility_model: true, clutter_map: true,
             clutter_map_geometry: polar}

  # ---- decision
  obstacles:
    plugin: org.pelorus.obstacle_manager
    rate_hz: 1
  colav:
    plugin: org.pelorus.sbmpc
    rate_hz: 0.2
    params: {scenario: "${scenario}", vessel: "${vessel}"}

connections:
  - {from: sim.nav, to: guidance.nav}
  - {from: sim.nav, to: autopilot.nav}
  - {from: guidance.guidance, to: autopilot.guidance}
  - {from: colav.colav, to: autopilot.colav}
  - {from: autopilot.actuator, to: sim.actuator, delay: true}

  - {from: sim.nav, to: radar_sim.nav}
  - {from: sim.truth, to: radar_sim.truth}
  - {from: radar_sim.spokes, to: plots.spokes}
  - {from: sim.nav, to: plots.nav}
  - {from: sim.nav, to: plot_sim.nav}
  - {from: sim.truth, to: plot_sim.truth}
  - {from: plots.plots, to: tracker.plots}
  - {from: plot_sim.plots, to: tracker.plots}
  - {from: sim.nav, to: tracker.nav}
  - {from: tracker.tracks, to: obstacles.tracks}
  - {from: sim.truth, to: obstacles.truth, enabled: "${perception} == truth"}
  - {from: sim.nav, to: obstacles.nav}

  - {from: sim.nav, to: colav.nav}
  - {from: obstacles.obstacles, to: colav.obstacles}
  - {from: guidance.guidance, to: colav.guidance}
