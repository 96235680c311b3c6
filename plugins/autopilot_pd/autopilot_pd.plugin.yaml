# Human-readable mirror of the compiled descriptor (src/autopilot_pd_plugin.cpp).
id: org.pelorus.autopilot_pd
kind: controller
name: PD course autopilot
version: 0.1.0
library: pelorus_autopilot_pd.so
inputs:
  - {name: nav, schema: pelorus.msg.NavState/1, required: true, description: "own-ship state; each message triggers one command (needs VALID_HEADING|VALID_VELOCITY)"}
  - {name: guidance, schema: pelorus.msg.GuidanceReference/1, required: true, description: "chi_d [rad, cw from north], u_d [m/s]; latest kept"}
  - {name: colav, schema: pelorus.msg.ColavCommand/1, required: false, description: "SB-MPC: offsets chi_c = chi_d + chi_m, u_c = u_d * u_m, or references mode"}
outputs:
  - {name: actuator, schema: pelorus.msg.ActuatorCommand/1, description: "saturated body forces surge X [N], sway Y [N], yaw N [N m] (+ = starboard); rudder_rad = 0"}
params:
  vessel: {type: path, required: true, description: "vessel parameter YAML (configs/vessels/*.yaml); model + default gains"}
  kp_u: {type: double, default: -1, unit: 1/s, range: [-1, 100], description: "speed loop gain; -1 = vessel file"}
  ki_u: {type: double, default: -1, unit: 1/s^2, range: [-1, 100], description: "speed integral gain; -1 = vessel file"}
  kp_psi: {type: double, default: -1, unit: 1/s^2, range: [-1, 1000], description: "heading loop gain; -1 = vessel file"}
  kd_psi: {type: double, default: -1, unit: s, range: [-1, 100], description: "yaw-rate damping time constant; -1 = vessel file"}
  ki_psi: {type: double, default: -1, unit: 1/s^3, range: [-1, 100], description: "heading integral gain; -1 = vessel file"}
  yaw_rate_max_deg_s: {type: double, default: -1, unit: deg/s, range: [-1, 180], description: "turn-rate limit, 0 = none; -1 = vessel file"}
  crab_compensation: {type: int, default: -1, range: [-1, 1], description: "1 on, 0 off, -1 = vessel file"}
  crab_filter_time_s: {type: double, default: -1, unit: s, range: [-1, 1000], description: "crab-angle low-pass time constant; -1 = vessel file"}
  colav_timeout_s: {type: double, default: 15, unit: s, range: [0, 3600], description: "ignore older ColavCommand (0 = never)"}
  guidance_timeout_s: {type: double, default: 5, unit: s, range: [0, 3600], description: "older guidance: hold course, zero speed (0 = never)"}
scheduling: "trigger: nav"
