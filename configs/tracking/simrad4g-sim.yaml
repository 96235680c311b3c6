# Tracking parameters for the SIMULATED Simrad Broadband 4G radar (plugins/radar_simrad: the
# spoke simulator + plot extractor of configs/default.yaml, and the plot-level model of
# configs/plots.yaml). ONE set for both radar models and every scenario; the same values are
# the `tracker:` params of configs/default.yaml in its `world: ideal`. In `world: realistic`
# (the default) configs/default.yaml starts the polar clutter map at the radar model's sea-clutter
# density (clutter_map_prior_density 4.5e-6 /m^2; the floor stays 1e-6), and sets
# birth_density 1e-8 /m^2 (initial existence 1.8e-3) and termination_grace_scans 2. Anything not listed is the plugin default
# (Table II: q = 0.0025, sigma_r 20 m, sigma_theta 2.3 deg, P_D 0.8, P_G 0.99, P_S 0.99,
# r0 0.2, v_max 15 m/s, P_C 0.95, P_T 0.1).
#
# Why these two changes (measured with plugins/ipda/tools/score_recording.py on the Fig. 4
# run, seeds 1-3, see plugins/ipda/README.md "Simulated Simrad 4G"):
# - clutter_density 1e-6 /m^2 instead of 1e-5: the simulated radar gives 0.01 clutter
#   plots/km^2 (plot model) or none at sea state 2 (spoke model), i.e. 1e-8 /m^2. With 1e-5
#   a 3.5 km target (cross-range sigma 140 m) has a likelihood ratio near 1 per detection and
#   took 70-95 s to confirm; 1e-6 confirms it in 2-4 scans while still assuming 100x more
#   clutter than the model makes (margin for sea state and unmodelled wakes/side lobes).
# - init_exclusion_probability 0.999999: a plot within the 5.3-sigma gate of a CONFIRMED
#   track starts no new track. The false confirmed tracks near the own ship were duplicates
#   born from a target's outlying plot (just outside its 99 % gate); at short range the small
#   gate makes such a duplicate confirm in 2 scans at 10-15 m/s, and it was too fast to be
#   merged (velocity differs by > 1.5 m/s). P_D stays 0.8 (below the models' 0.9/0.95) so a
#   confirmed track survives 5 consecutive misses rather than 3: with 0.9 three runs of three
#   misses in 2100 target-scans caused breaks and a 77 m closest approach.
tracker:
  clutter_density: 1.0e-6
  init_exclusion_probability: 0.999999
  # Parameters that follow the sensor (issue 16): the noise of each plot as the radar declares
  # it (its error model; 20 m / 2.3 deg today), P_D estimated on line from the confirmed tracks
  # (0.8 is the prior), with the visibility model so that a high estimated P_D does not make
  # a few consecutive misses fatal (without it the online P_D broke a track in the Fig. 4
  # run), and a polar clutter map around the antenna (sea clutter) above the 1e-6 floor.
  use_plot_sigmas: true
  detection_probability_online: true
  visibility_model: true
  clutter_map: true
  clutter_map_geometry: polar
