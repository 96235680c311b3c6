# Tracking parameters for the Autoferry sensor-fusion dataset (NTNU milliAmpere, Trondheim
# harbour, radar = sensorID 2), used by `pelorus track-eval` (plugins/ipda). ONE parameter set
# for scenarios 2-6; nothing here is per scenario.
#
# How it was chosen: a random + local search over the tracker parameters with ipda_replay,
# minimising the 5-scenario mean GOSPA plus penalties for track breaks, false tracks and missing
# coverage (the four figures of issue 5). The radar of this dataset is a short-range (500 m)
# harbour radar whose plots are much tighter than Table II's 20 m / 2.3 deg; the residual
# position error is dominated by the GNSS-antenna-vs-hull offset (metres, heading dependent),
# which the large process noise absorbs. Occlusions (targets in each other's or the quay's
# shadow for up to ~15 s) are carried by the visibility model (IPDA Markov chain two).
# Clutter is sea clutter and wakes in bursts rather than fixed reflectors (the plots contain no
# land echoes), so the non-parametric clutter density (m_k / V_k per gate) is used; the
# clutter map does not change the result with it and is off.
tracker:
  process_noise: 0.1373           # (0.37 m/s^2)^2: manoeuvring leisure craft + antenna offset
  sigma_range_m: 1.0
  sigma_bearing_deg: 0.4889
  sigma_cartesian_m: 0.0
  detection_probability: 0.8961
  gate_probability: 0.99
  clutter_model: nonparametric
  clutter_density: 2.993e-05      # only a floor with the non-parametric model
  clutter_map: false
  survival_probability: 0.9804    # per markov_interval_s
  markov_interval_s: 2.8
  visibility_model: true
  visibility_loss_probability: 0.02506
  visibility_recovery_probability: 0.3906
  initial_existence: 0.07763
  termination_grace_scans: 1
  max_speed_mps: 4.381            # velocity prior sigma_v = v_max / sqrt(3) = 2.5 m/s
  confirm_threshold: 0.95         # P_C, Table II
  terminate_threshold: 0.1        # P_T, Table II
source:
  # Declared noise of the replayed plots (the dataset has none); used only by trackers
  # that read the plots' covariance (org.pelorus.ipda uses its own sigmas above).
  sigma_range_m: 4.0
  sigma_bearing_deg: 1.0
  sensor_id: 2
scoring:
  gospa_c: 20
  gospa_p: 2
  gospa_alpha: 2
  pair_distance_m: 20
