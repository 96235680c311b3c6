# Pelorus default graph: the paper's full chain on the Telemetron-class own ship.
#
#   sim_world --truth--> radar simulator --spokes--> plot extraction --plots--> IPDA
#   --tracks--> obstacle manager --obstacles--> SB-MPC --colav--> autopilot_pd <--guidance-- LOS
#   autopilot_pd --actuator--> sim_world (delayed one tick: the physical feedback loop)
#
# Scenario: the paper's Fig. 4 run (non-cooperating head-on + crossing from port).
# Swap the tracker with one line: `--set vars.tracker=jipda` (joint association,
# plugins/jipda) instead of the paper's parallel IPDAs; the parameters below serve both.
# Swap perception with one line: `perception: truth` (configs/ground-truth.yaml) feeds
# the simulator's ground truth straight to the obstacle manager; `perception: plots`
# (configs/plots.yaml) replaces the spoke-level radar by the fast plot-level model.
#
# The world: `world: realistic` (default) or `world: ideal` switches the whole bundle
# (scenarios/README.md, "Worlds"):
#   realistic  radar plots with the paper's field error budget (Table II: sigma_r 20 m,
#              sigma_theta 2.3 deg as the effective plot error: beam width, target extent,
#              heading and GNSS errors), sea state 3 with residual sea-clutter plots at the
#              density measured on the Autoferry radar (4.5 per km^2, 50-1000 m around the
#              own ship, ~14 per scan), the tracker's clutter density set to that model;
#              the simulated own hull differs from the vessel file SB-MPC and the autopilot use
#              (+-15 % mass/inertia, damping, thrust per seed), a current up to 0.3 m/s in a
#              random direction per seed, Seapath 330+ navigation noise where the scenario
#              gives none.
#   ideal      the radar renders the geometry almost exactly, sea state 2 gives no clutter
#              plots, the hull is the vessel file, no current beyond the scenario's.
# Seeds: seed k > 0 also varies the scenario (other vessels' timing, track, course, speed;
# own start heading); seed 0 is the nominal scenario (sim.perturb_seed = ${seed}).
schema: pelorus.graph/1
name: default
vars:
  scenario: !path ../scenarios/paper/fig4_noncooperating_headon_crossing_port.yaml
  vessel: !path vessels/telemetron.yaml
  perception: radar          # radar | plots | truth
  world: realistic           # realistic | ideal
  tracker: ipda              # ipda | jipda: the tracker plugin (org.pelorus.<tracker>), same ports and params
clock: {mode: sim, seed: 1}
# Raw radar video is ~0.8 GB per run; keep it out of the recording unless asked
# for (`--set` cannot clear a list: record it with an overlay without this key).
record_exclude: [/radar_sim/spokes]

nodes:
  sim:
    plugin: org.pelorus.sim_world
    rate_hz: 10
    params:
      scenario: "${scenario}"
      dt: 0.05
      default_own_vessel: "${vessel}"
      perturb_seed: "${seed}"
      model_mismatch_frac: "${world} == realistic ? 0.15 : 0"
      current_max_mps: "${world} == realistic ? 0.3 : 0"
      default_nav_noise: "${world} == realistic"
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
    params:
      scenario: "${scenario}"
      sea_state: "${world} == realistic ? 3 : 2"
      range_jitter_m: "${world} == realistic ? 20 : 0"
      bearing_jitter_deg: "${world} == realistic ? 2.3 : 0"
      false_plots_per_scan: "${world} == realistic ? 14.1 : 0"
      false_plot_min_range_m: "${world} == realistic ? 50 : 200"
      false_plot_max_range_m: "${world} == realistic ? 1000 : 0"
  plots:
    plugin: org.pelorus.radar_simrad.plot_extractor
    enabled: "${perception} == radar"
    trigger: spokes
    # The scenario's land polygons (the chart) mask land echoes; none in open-water scenarios.
    params: {scenario: "${scenario}"}
  plot_sim:
    plugin: org.pelorus.radar_simrad.plot_simulator
    enabled: "${perception} == plots"
    rate_hz: 10
    params:
      false_plots_per_scan: "${world} == realistic ? 14.1 : 0"
      false_plot_min_range_m: "${world} == realistic ? 50 : 200"
      false_plot_max_range_m: "${world} == realistic ? 1000 : 0"
  tracker:
    plugin: org.pelorus.${tracker}
    enabled: "${perception} != truth"
    trigger: plots
    # One set for the simulated Simrad 4G (spoke and plot models): configs/tracking/simrad4g-sim.yaml.
    # Noise from each plot (the extractor's error model: the paper's 20 m / 2.3 deg), P_D
    # estimated on line, a polar clutter map around the antenna (sea clutter) above the
    # open-sea floor clutter_density = 1e-6 /m^2. Realistic world: the map starts from the
    # radar model's sea-clutter density near the antenna (clutter_map_prior_density 4.5e-6 /m^2
    # = 4.5 per km^2, forgotten as the map learns), so far targets are not judged against the
    # near-range clutter (with 4.5e-6 everywhere the Fig. 4 targets confirmed 150-290 s into the
    # run and a 40 s track loss in Imazu 1 ended at 19 m); a new track's prior existence comes
    # from the local density (r0 = P_D b / (lambda + P_D b) with a birth density b = 1e-8 /m^2
    # per scan): with r0 = 0.2 two clutter plots in a row confirm a track. r0 < P_T, so a new
    # track gets two scans before the termination test.
    params:
      clutter_density: 1.0e-6
      clutter_map_prior_density: "${world} == realistic ? 4.5e-6 : 0"
      birth_density: "${world} == realistic ? 1.0e-8 : 0"
      termination_grace_scans: "${world} == realistic ? 2 : 0"
      init_exclusion_probability: 0.999999
      use_plot_sigmas: true
      detection_probability_online: true
      visibility_model: true
      clutter_map: true
      clutter_map_geometry: polar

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
