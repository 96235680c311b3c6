# Tracking parameters for the Autoferry sensor-fusion dataset (NTNU milliAmpere, Trondheim
# harbour, radar = sensorID 2), used by `pelorus track-eval` (plugins/ipda). ONE parameter set
# for scenarios 2-6; nothing here is per scenario.
#
# How it was chosen (plugins/ipda/README.md, "Leave-one-scenario-out"): the procedure is the one
# that wins leave-one-scenario-out (`pelorus track-eval data/autoferry-sensor-fusion --cv`
# with detection_probability_online and use_plot_sigmas on, the IMM, objective with coverage weight
# 50: `--cv --set motion_model=imm --cv-coverage-weight 50`); the values marked "search" are that
# procedure's search on all five scenarios, so their score on scenarios 2-6 is IN-SAMPLE. The
# held-out figure of the procedure is the one to quote.
#
# What follows the sensor instead of the scenario: P_D is estimated on line from the confirmed
# tracks (detection_probability is only its prior); the clutter density is Musicki's
# non-parametric m_k / V_k per gate (this radar's clutter is sea clutter and wakes in bursts,
# no land echoes; a clutter map lost leave-one-out: it turned bursts into tracks); the
# measurement noise is the radar's declared error model (source section), read from each plot.
tracker:
  process_noise: 0.0125479         # search: steady IMM mode, (0.11 m/s^2)^2
  motion_model: imm                # IMM of two NCV models (eq. 13): a boat holding course and one turning
  imm_process_noise_high: 0.295095  # search: manoeuvring mode, (0.54 m/s^2)^2 (turns at short range, scenario 6)
  imm_switch_probability: 0.05     # per markov_interval_s (fixed; searched it lost leave-one-out)
  use_plot_sigmas: true            # sigma_range/bearing of each plot (the source's error model)
  sigma_cartesian_m: 0.0
  detection_probability: 0.9       # prior of the online estimate
  detection_probability_online: true
  gate_probability: 0.99
  clutter_model: nonparametric
  clutter_map: false
  survival_probability: 0.954334   # search; per markov_interval_s
  markov_interval_s: 2.8
  visibility_model: true           # occlusions behind boats and the quay (IPDA Markov chain two)
  visibility_loss_probability: 0.0260507  # search
  visibility_recovery_probability: 0.455461  # search
  initial_existence: 0.102267      # search
  termination_grace_scans: 1
  # Re-initiation (plugins/ipda/README.md, eq. 12): a confirmed track lost to an occlusion or a
  # merged echo is kept predicted for 30 s (the longest shadow behind a boat or quay seen in
  # this harbour is ~15 s); a track confirmed in its gate takes its ID, and a plot in its gate
  # starts a track at reinit_existence instead of initial_existence.
  reinit_window_s: 30
  reinit_existence: 0.587917       # search
  max_speed_mps: 6.40167           # search; sigma_v = v_max / sqrt(3) = 3.7 m/s
  confirm_threshold: 0.95          # P_C, Table II
  terminate_threshold: 0.1         # P_T, Table II
source:
  # The radar's error model as declared on every plot (the dataset states none; search).
  # Trackers that read the plots' covariance or sigmas use it.
  sigma_range_m: 0.460289
  sigma_bearing_deg: 0.614833
  sensor_id: 2
scoring:
  gospa_c: 20
  gospa_p: 2
  gospa_alpha: 2
  pair_distance_m: 20
