# Human-readable mirror of the compiled descriptor (src/plugin.cpp).
id: org.pelorus.obstacle_manager
kind: obstacle_manager
name: Obstacle manager (Kufoalor et al. 2019, Sec. III-E)
version: 0.1.0
library: pelorus_obstacle_manager.so
inputs:
  - {name: tracks, schema: pelorus.msg.Tracks/1, required: false, description: "confirmed + terminated tracks; preliminary ignored"}
  - {name: truth, schema: pelorus.msg.GroundTruth/1, required: false, description: "ground truth; own ship (PEL_VESSEL_OWN_SHIP) skipped"}
  - {name: nav, schema: pelorus.msg.NavState/1, required: false, description: "own position for max_range_m gating"}
outputs:
  - {name: obstacles, schema: pelorus.msg.Obstacles/1, description: "published on every step, sorted by (source, id)"}
params:
  t_min_track_s: {type: double, default: 15.0, unit: s, range: [0, 3600], description: "terminated tracks younger than this are dropped at once"}
  t_lost_max_s: {type: double, default: 60.0, unit: s, range: [0, 3600], description: "lost obstacles dropped after this"}
  sample_time_s: {type: double, default: 5.0, unit: s, range: [0.01, 600], description: "T_s of eq. (4)"}
  q_l: {type: double, default: 1.0, range: [1, 10], description: "exponent of eq. (4)"}
  max_position_sigma_m: {type: double, default: 100.0, unit: m, range: [0.1, 1e5], description: "lost obstacle dropped when position sigma exceeds this"}
  default_length_m: {type: double, default: 10.0, unit: m, range: [0.1, 1000], description: "L_i if the source has none"}
  default_width_m: {type: double, default: 3.0, unit: m, range: [0.1, 1000]}
  use_source_length: {type: bool, default: true, description: "use track/truth length when > 0"}
  meas_sigma_pos_m: {type: double, default: 10.0, unit: m, range: [0.01, 1e4], description: "KF measurement sigma (deliberately high)"}
  meas_sigma_vel_mps: {type: double, default: 0.5, unit: m/s, range: [0.001, 100]}
  accel_sigma_mps2: {type: double, default: 0.05, unit: m/s^2, range: [1e-4, 10], description: "NCV process noise"}
  init_sigma_pos_m: {type: double, default: 10.0, unit: m, range: [0.01, 1e4]}
  init_sigma_vel_mps: {type: double, default: 1.0, unit: m/s, range: [0.001, 100]}
  max_speed_mps: {type: double, default: 40.0, unit: m/s, range: [0.1, 1000], description: "faster measurements rejected"}
  jump_gate_m: {type: double, default: 200.0, unit: m, range: [1, 1e5], description: "jump larger than this restarts the obstacle (id reuse)"}
  jump_gate_sigmas: {type: double, default: 6.0, range: [0.1, 100]}
  max_range_m: {type: double, default: 0.0, unit: m, range: [0, 1e6], description: "0 = off"}
  scenario: {type: path, default: "", description: "scenario file: tracks on its land polygons (graph frame) are ignored"}
  land_margin_m: {type: double, default: 0.0, unit: m, range: [0, 1e4], description: "ignore tracks this close to land too (with scenario)"}
