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
scheduling: "periodic (rate_hz in the graph, e.g. 10)"
