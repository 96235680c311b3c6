# Generic 12 m x 3 m displacement workboat ("OSD1" slot in the scenarios), ~8 kn,
# single rudder. NOT identified from a real vessel: plausible values chosen so that
#   - full thrust gives 4.12 m/s = 8.0 kn (100 u + 300 u^2 = 5500 N),
#   - full rudder gives a steady turn rate of about 11 deg/s,
#   - added mass ~5 % of m in surge, ~10 % in sway (kept small: the destabilising Munk moment, see munkholmen2.yaml), ~20 % of Iz in yaw,
#   - Iz = m (L/4)^2.
name: osd1
description: generic 12 m workboat, plausible parameters, not identified
length_m: 12.0
width_m: 3.0
max_speed_kn: 8.0
rigid_body:
  mass_kg: 8000.0
  inertia_z_kgm2: 72000.0
  cg_x_m: 0.0
added_mass: {X_udot: -400.0, Y_vdot: -800.0, Y_rdot: 0.0, N_vdot: 0.0, N_rdot: -14400.0}
linear_damping: {X_u: -100.0, Y_v: -800.0, Y_r: 0.0, N_v: 0.0, N_r: -20000.0}
quadratic_damping: {X_uu: -300.0, Y_vv: -3000.0, N_rr: -40000.0}
cubic_damping: {X_uuu: 0.0, Y_vvv: 0.0, N_rrr: 0.0}
actuators:
  surge_force_n: [-2750.0, 5500.0]
  sway_force_n: [-1000.0, 1000.0]
  yaw: rudder_lever
  rudder_lever_m: 5.5
autopilot:
  kp_u: 0.5
  ki_u: 0.0
  kp_psi: 2.0
  kd_psi: 1.5
  ki_psi: 0.0
  yaw_rate_max_deg_s: 8.0
  crab_compensation: true
  crab_filter_time_s: 10.0
  crab_freeze_yaw_rate_deg_s: 1.0
