# Human-readable mirror of the compiled descriptor (src/sim_world_plugin.cpp).
id: org.pelorus.sim_world
kind: simulator
name: Simulated world
version: 0.1.0
library: pelorus_sim_world.so
inputs:
  - {name: actuator, schema: pelorus.msg.ActuatorCommand/1, required: false, description: "forces on the own ship, held until the next message; zero force before the first"}
outputs:
  - {name: nav, schema: pelorus.msg.NavState/1, description: "own-ship navigation solution every step (noisy if nav_noise)"}
  - {name: truth, schema: pelorus.msg.GroundTruth/1, description: "every vessel every step; own ship id 0 with PEL_VESSEL_OWN_SHIP, others 1..N in scenario order"}
params:
  scenario: {type: path, required: true, description: "scenario file, pelorus.scenario/1 or colav-simulator YAML (auto-detected)"}
  dt: {type: double, default: 0.05, unit: s, range: [0.001, 1.0], description: "integration substep, independent of rate_hz"}
  nav_noise: {type: bool, default: true, description: "add the scenario's environment.nav_noise (seeded by the host's node seed)"}
  own_vessel: {type: path, default: "", description: "vessel parameter file for the own ship; overrides the scenario's"}
  default_own_vessel: {type: path, default: "", description: "vessel parameter file for the own ship of scenarios that name none (colav-simulator files); the scenario's own choice wins"}
  vessel_dir: {type: path, default: "", description: "folder of vessel files used for colav-simulator model names (e.g. configs/vessels)"}
  summary_out: {type: path, default: "", description: "write the end-of-run summary as JSON to this file"}
  stop_at_end: {type: bool, default: true, description: "request_stop once the scenario duration is reached"}
  perturb_seed: {type: int, default: 0, range: [0, 2147483647], description: "seed k > 0 varies the world within the bounds below (configs/default.yaml passes ${seed}); 0 = the nominal scenario"}
  perturb_geometry: {type: bool, default: true, description: "with perturb_seed > 0: vary the other vessels and the own start heading"}
  perturb_cross_track_m: {type: double, default: 40.0, unit: m, range: [0, 10000], description: "bound of each vessel's shift across its course"}
  perturb_timing_s: {type: double, default: 10.0, unit: s, range: [0, 3600], description: "bound of the change of the time each vessel reaches its nominal CPA point"}
  perturb_course_deg: {type: double, default: 5.0, unit: deg, range: [0, 90], description: "bound of the rotation of each vessel's plan about its nominal CPA point"}
  perturb_speed_frac: {type: double, default: 0.10, range: [0, 0.9], description: "bound of the relative change of each vessel's speeds"}
  perturb_own_heading_deg: {type: double, default: 5.0, unit: deg, range: [0, 180], description: "bound of the own ship's start heading (and course) offset"}
  model_mismatch_frac: {type: double, default: 0.0, range: [0, 0.9], description: "with perturb_seed > 0: bound of the relative change of the simulated own hull's mass/inertia, damping and thrust (realistic world: 0.15)"}
  current_max_mps: {type: double, default: 0.0, unit: m/s, range: [0, 10], description: "with perturb_seed > 0: added current of random direction, strength uniform up to this (realistic world: 0.3)"}
  default_nav_noise: {type: bool, default: false, description: "scenarios without environment.nav_noise get the paper's Seapath 330+ accuracy"}
scheduling: "periodic (rate_hz in the graph, e.g. 10)"
