# Human-readable mirror of the descriptors compiled into pelorus_jipda.so
# (authoritative: `pelorus plugins --json`).
library: pelorus_jipda
plugins:
  - id: org.pelorus.jipda
    kind: tracker
    version: 1.0.0
    description: >
      Joint IPDA (Musicki & Evans 2004): tracks whose gates share plots form clusters; every
      feasible joint association event of a cluster is enumerated exactly (each track at most one
      plot, each plot at most one track) and each track's existence and PDA weights follow from
      the event marginals. A track alone in its cluster gets the IPDA update. Clusters over
      max_cluster_tracks or max_joint_events fall back to the parallel IPDA update. Everything
      else (NCV, polar noise, gating, existence chain, initiation, merging, clutter map, online
      P_D, parameters) is the IPDA core's: a drop-in for org.pelorus.ipda.
    inputs:
      - {name: plots, schema: pelorus.msg.RadarPlots/1, required: true, note: "trigger the node on it"}
      - {name: nav, schema: pelorus.msg.NavState/1, required: false}
    outputs:
      - {name: tracks, schema: pelorus.msg.Tracks/1, note: "CONFIRMED tracks + one TERMINATED entry per confirmed track ending this scan"}
      - {name: preliminary, schema: pelorus.msg.Tracks/1, note: "PRELIMINARY tracks (debug)"}
    params:   # name: [type, default, min, max, unit] -- description
      process_noise: [double, 0.0025, 0, 100, "m^2/s^4"]            # q (Table II (0.05)^2)
      sigma_range_m: [double, 20.0, 0.01, 1000, m]                  # Table II
      sigma_bearing_deg: [double, 2.3, 0.001, 45, deg]              # Table II
      sigma_cartesian_m: [double, 0.0, 0, 1000, m]                  # isotropic floor (target extent)
      use_plot_sigmas: [bool, false]                                # take sigmas from the plots
      detection_probability: [double, 0.8, 0.01, 0.999]             # P_D (prior when online)
      detection_probability_online: [bool, false]                   # estimate P_D on line
      detection_probability_time_constant_s: [double, 300, 1, 1e6, s]
      detection_probability_prior_scans: [double, 20, 0, 1e6]
      gate_probability: [double, 0.99, 0.5, 0.999999]               # P_G
      init_exclusion_probability: [double, 0, 0, 0.999999]          # no births near confirmed tracks
      clutter_model: [string, parametric]                           # parametric | nonparametric
      clutter_density: [double, 1e-5, 1e-12, 1, "1/m^2"]            # lambda (floor with clutter map)
      clutter_map: [bool, false]
      clutter_map_cell_m: [double, 10, 1, 1000, m]
      clutter_map_time_constant_s: [double, 60, 1, 1e6, s]
      clutter_map_geometry: [string, ned]                           # ned | polar (around the antenna)
      clutter_map_range_cell_m: [double, 50, 1, 1e5, m]
      clutter_map_bearing_cell_deg: [double, 10, 0.1, 90, deg]
      clutter_map_prior_density: [double, 0, 0, 1, "1/m^2"]         # polar map start (0 = clutter_density)
      survival_probability: [double, 0.99, 0.5, 1]                  # per markov_interval_s
      markov_interval_s: [double, 2.8, 0.01, 1000, s]
      visibility_model: [bool, false]                               # IPDA Markov chain two
      visibility_loss_probability: [double, 0.1, 0, 1]
      visibility_recovery_probability: [double, 0.1, 0, 1]
      initial_existence: [double, 0.2, 1e-6, 0.99]
      birth_density: [double, 0.0, 0, 1, "1/m^2"]
      max_speed_mps: [double, 15, 0.1, 100, m/s]
      confirm_threshold: [double, 0.95, 0.5, 0.999999]              # P_C
      terminate_threshold: [double, 0.1, 1e-6, 0.5]                 # P_T
      max_coast_s: [double, 0, 0, 1e6, s]
      termination_grace_scans: [int, 0, 0, 10]
      merge_threshold: [double, 7.78, 0, 1000]
      merge_max_distance_m: [double, 30, 0, 1e5, m]
      merge_distance_m: [double, 10, 0, 1e5, m]
      merge_speed_diff_mps: [double, 1.5, 0, 100, m/s]
      grid_cell_m: [double, 50, 1, 1e6, m]
      max_tracks: [int, 5000, 1, 1000000]
      sensor_from_nav: [bool, false]
      max_logged_rejections: [int, 20, 0, 1000000]
      max_cluster_tracks: [int, 8, 1, 64]                           # exact joint enumeration up to this many tracks
      max_joint_events: [int, 20000, 1, 10000000]                   # ... and this many feasible events
