# Generic 14 m x 6 m harbour tug of the Munkholmen II size class, max ~10 kn, with
# azimuth thrusters (independent yaw moment). NOT identified from a real vessel:
# plausible values chosen so that
#   - full thrust gives 5.15 m/s = 10.0 kn (600 u + 800 u^2 = 24300 N),
#   - full yaw moment gives a steady turn rate of about 6 deg/s at any speed,
#   - added mass is ~5 % of m in surge, ~10 % in sway (kept small: the Munk moment (X_udot - Y_vdot) u v is destabilising and this model has no N_v lift term to balance it), ~20 % of Iz in yaw,
#   - Iz = m (L/4)^2.
# Used for obstacle vessels with dynamics and as a slower own ship.
name: munkholmen2
description: generic 14 m tug (Munkholmen II class), plausible parameters, not identified
length_m: 14.0
width_m: 6.0
max_speed_kn: 10.0
rigid_body:
  mass_kg: 30000.0
  inertia_z_kgm2: 367500.0
  cg_x_m: 0.0
added_mass: {X_udot: -1500.0, Y_vdot: -3000.0, Y_rdot: 0.0, N_vdot: 0.0, N_rdot: -73500.0}
linear_damping: {X_u: -600.0, Y_v: -4000.0, Y_r: 0.0, N_v: 0.0, N_r: -60000.0}
quadratic_damping: {X_uu: -800.0, Y_vv: -15000.0, N_rr: -200000.0}
cubic_damping: {X_uuu: 0.0, Y_vvv: 0.0, N_rrr: 0.0}
actuators:
  surge_force_n: [-12000.0, 24300.0]
  sway_force_n: [-3000.0, 3000.0]
  yaw: independent
  yaw_moment_nm: [-8500.0, 8500.0]
autopilot:
  kp_u: 0.5
  ki_u: 0.0
  kp_psi: 0.5
  kd_psi: 2.5
  ki_psi: 0.0
  yaw_rate_max_deg_s: 5.0
  crab_compensation: true
  crab_filter_time_s: 20.0
  crab_freeze_yaw_rate_deg_s: 0.5
