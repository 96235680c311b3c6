# Tracking parameters for the Autoferry sensor-fusion dataset (radar, sensorID 2),
# used by `pelorus track-eval` (plugins/ipda). ONE parameter set for every scenario.
tracker:
  process_noise: 0.05
  sigma_range_m: 5.0
  sigma_bearing_deg: 1.5
  sigma_cartesian_m: 4.0
  detection_probability: 0.85
  clutter_density: 5.0e-6
  initial_existence: 0.2
  max_speed_mps: 10.0
source:
  sigma_range_m: 5.0
  sigma_bearing_deg: 1.5
scoring:
  gospa_c: 20
  gospa_p: 2
  gospa_alpha: 2
  pair_distance_m: 20
