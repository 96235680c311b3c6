# Telemetron-class ASV (Maritime Robotics; the paper's own ship). 3-DOF model values
# from NTNU psbmpc (ship_model.cpp) and colav-simulator (models.py TelemetronParams) (the two code bases
# agree); length/width from the paper's Table I (8 m x 3 m, max speed 34 kn).
# Format: libs/marine/README.md. Units SI, Fossen sign convention (damping < 0).
# Full thrust gives u = 9.67 m/s (50 u + 135 u^2 = 13100), below the 34 kn of the
# real boat's planing regime, which this displacement-type model does not cover.
name: telemetron
description: Telemetron-class 8 m planing ASV, reference SB-MPC prediction model
length_m: 8.0
width_m: 3.0
max_speed_kn: 34.0
rigid_body:
  mass_kg: 3980.0
  inertia_z_kgm2: 19703.0
  cg_x_m: 0.0
added_mass: {X_udot: 0.0, Y_vdot: 0.0, Y_rdot: 0.0, N_vdot: 0.0, N_rdot: 0.0}
linear_damping: {X_u: -50.0, Y_v: -200.0, Y_r: 0.0, N_v: 0.0, N_r: -1281.0}
quadratic_damping: {X_uu: -135.0, Y_vv: -2000.0, N_rr: 0.0}
cubic_damping: {X_uuu: 0.0, Y_vvv: 0.0, N_rrr: -3224.0}
actuators:
  surge_force_n: [-6550.0, 13100.0]
  sway_force_n: [-645.0, 645.0]
  yaw: rudder_lever          # yaw moment = rudder_lever_m * Fy (as in the reference)
  rudder_lever_m: 4.0
autopilot:
  # Reference gains (Kp_u 1, Kp_psi 5, Kd_psi 1). Added for good behaviour, see
  # libs/marine/README.md: the turn-rate limit (reference r_max 15 deg/s) and the
  # crab-angle filter. Integral terms stay off as in the reference.
  kp_u: 1.0
  ki_u: 0.0
  kp_psi: 5.0
  kd_psi: 1.0
  ki_psi: 0.0
  yaw_rate_max_deg_s: 15.0
  crab_compensation: true
  crab_filter_time_s: 10.0
  crab_freeze_yaw_rate_deg_s: 1.146
