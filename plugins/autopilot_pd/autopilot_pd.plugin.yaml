# Generated from the descriptors compiled into pelorus_autopilot_pd.so by `pelorus plugins --manifest`
# (scripts/manifests.sh); do not edit: change the plugin's descriptor and regenerate.
# CTest's manifest check fails when this file and the library disagree.
library: pelorus_autopilot_pd
plugins:
  - id: org.pelorus.autopilot_pd
    kind: controller
    name: PD course autopilot
    vendor: Pelorus
    version: 0.1.0
    description: PD heading control with yaw-rate damping, crab-angle compensation and a turn-rate limit, plus feedback-linearising speed control, on the 3-DOF vessel model of pelorus::marine (the same code SB-MPC predicts with). chi_c = chi_d + chi_m, u_c = u_d * u_m.
    inputs:
      - {name: nav, id: 395242994, schema: pelorus.msg.NavState/1, required: true, description: own-ship state; each message triggers one command}
      - {name: guidance, id: 2009492183, schema: pelorus.msg.GuidanceReference/1, required: true, description: "chi_d, u_d from LOS guidance (latest kept)"}
      - {name: colav, id: 828095794, schema: pelorus.msg.ColavCommand/1, required: false, description: optional SB-MPC modification (offsets or references)}
    outputs:
      - {name: actuator, id: 211742486, schema: pelorus.msg.ActuatorCommand/1, description: "saturated body forces tau = (X, Y, N)"}
    params:
      - name: vessel
        type: path
        required: true
        description: vessel parameter YAML (configs/vessels/*.yaml)
      - name: kp_u
        type: double
        min: 0
        max: 100
        unit: 1/s
        description: speed loop gain; absent = value of the vessel file
      - name: ki_u
        type: double
        min: 0
        max: 100
        unit: 1/s^2
        description: speed integral gain (anti-windup); absent = vessel file
      - name: kp_psi
        type: double
        min: 0
        max: 1000
        unit: 1/s^2
        description: heading loop gain; absent = vessel file
      - name: kd_psi
        type: double
        min: 0
        max: 100
        unit: s
        description: yaw-rate damping time constant; absent = vessel file
      - name: ki_psi
        type: double
        min: 0
        max: 100
        unit: 1/s^3
        description: heading integral gain (anti-windup); absent = vessel file
      - name: yaw_rate_max_deg_s
        type: double
        min: 0
        max: 180
        unit: deg/s
        description: turn-rate limit of the heading loop, 0 = none; absent = vessel file
      - name: crab_compensation
        type: bool
        description: course-to-heading crab-angle compensation; absent = vessel file
      - name: crab_filter_time_s
        type: double
        min: 0
        max: 1000
        unit: s
        description: low-pass time constant of the crab angle; absent = vessel file
      - name: colav_timeout_s
        type: double
        default: 15
        min: 0
        max: 3600
        unit: s
        description: ignore a ColavCommand older than this (0 = never)
      - name: guidance_timeout_s
        type: double
        default: 5
        min: 0
        max: 3600
        unit: s
        description: "older guidance: hold course, zero speed (0 = never)"
commands:
  []
