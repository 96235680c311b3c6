/* SPDX-License-Identifier: Apache-2.0 */
/* pelorus.msg.GuidanceReference/1, ColavCommand/1, ColavDiagnostics/1,
 * ActuatorCommand/1 — the guidance and control chain.
 *
 * Guidance produces the desired course/speed (chi_d, u_d); collision avoidance
 * modifies them (chi_c = chi_d + chi_m, u_c = u_d * u_m, paper Section III-A);
 * the autopilot turns the commanded references into forces. Angles radians,
 * clockwise from north; a positive course offset is a turn to starboard. */
#ifndef PELORUS_ABI_MSG_CONTROL_H
#define PELORUS_ABI_MSG_CONTROL_H
#include "../schema.h"
#ifdef __cplusplus
extern "C" {
#endif

#define PEL_SCHEMA_GUIDANCE_REFERENCE "pelorus.msg.GuidanceReference"
#define PEL_SCHEMA_GUIDANCE_REFERENCE_VERSION 1u
#define PEL_SCHEMA_COLAV_COMMAND "pelorus.msg.ColavCommand"
#define PEL_SCHEMA_COLAV_COMMAND_VERSION 1u
#define PEL_SCHEMA_COLAV_DIAGNOSTICS "pelorus.msg.ColavDiagnostics"
#define PEL_SCHEMA_COLAV_DIAGNOSTICS_VERSION 1u
#define PEL_SCHEMA_ACTUATOR_COMMAND "pelorus.msg.ActuatorCommand"
#define PEL_SCHEMA_ACTUATOR_COMMAND_VERSION 1u

typedef struct pel_guidance_reference {
  pel_header_t header;
  double course_rad;    /* chi_d */
  double speed_mps;     /* u_d */
  double cross_track_m; /* signed, positive = own ship starboard of the path */
  double along_track_m; /* distance sailed along the current leg */
  uint32_t leg;         /* index of the active leg (from waypoint leg .. leg+1) */
  uint32_t finished;    /* 1 after the last waypoint */
} pel_guidance_reference_t;

typedef enum pel_colav_mode {
  PEL_COLAV_OFFSETS = 0,   /* apply course_offset_rad / speed_factor to guidance */
  PEL_COLAV_REFERENCES = 1 /* use course_ref_rad / speed_ref_mps directly */
} pel_colav_mode_t;

typedef struct pel_colav_command {
  pel_header_t header;
  uint32_t mode;            /* pel_colav_mode_t */
  uint32_t active;          /* 1 while an obstacle is within the activation range */
  double course_offset_rad; /* chi_m, positive = starboard */
  double speed_factor;      /* u_m in [0, 1] (or more) */
  double course_ref_rad;    /* valid in PEL_COLAV_REFERENCES mode */
  double speed_ref_mps;
  int32_t behaviour; /* index into the diagnostics' behaviour list, -1 none */
  uint32_t reserved;
} pel_colav_command_t;

typedef struct pel_colav_behaviour_cost {
  double course_offset_rad;
  double speed_factor;
  double total;            /* H^k */
  double collision;        /* max over obstacles of the collision part */
  double colregs;          /* ... of the COLREGs part */
  double transitional;     /* ... of the transitional part */
  double effort;           /* f */
  double grounding;        /* g */
  uint64_t worst_obstacle; /* id of the obstacle giving the max, 0 if none */
} pel_colav_behaviour_cost_t;

typedef enum pel_colregs_situation {
  PEL_SITUATION_NONE = 0,
  PEL_SITUATION_HEAD_ON = 1,
  PEL_SITUATION_CROSSING_FROM_STARBOARD = 2, /* own ship gives way */
  PEL_SITUATION_CROSSING_FROM_PORT = 3,      /* own ship stands on */
  PEL_SITUATION_OVERTAKING = 4,              /* own ship overtakes */
  PEL_SITUATION_OVERTAKEN = 5                /* own ship is overtaken */
} pel_colregs_situation_t;

typedef struct pel_colav_obstacle_diag {
  uint64_t id;
  uint32_t situation; /* pel_colregs_situation_t at t0 */
  uint32_t branches;  /* prediction branches evaluated */
  double range_m;
  double bearing_rad; /* true bearing from own ship */
  double cpa_m;       /* nominal CPA for the chosen behaviour */
  double tcpa_s;
  double cost; /* this obstacle's term for the chosen behaviour */
  double loss_factor;
} pel_colav_obstacle_diag_t;

typedef struct pel_colav_diagnostics {
  pel_header_t header;
  int32_t chosen; /* index into behaviours */
  uint32_t active;
  double compute_time_s; /* wall time of the decision (diagnostic only, not deterministic) */
  pel_span_t behaviours; /* of pel_colav_behaviour_cost_t */
  pel_span_t obstacles;  /* of pel_colav_obstacle_diag_t */
} pel_colav_diagnostics_t;

typedef struct pel_actuator_command {
  pel_header_t header;
  double surge_force_n; /* tau_X, body x */
  double sway_force_n;  /* tau_Y, body y */
  double yaw_moment_nm; /* tau_N, positive turns to starboard */
  double rudder_rad;    /* equivalent rudder angle if the vessel has one, else 0 */
} pel_actuator_command_t;

/* The descriptors of the guidance and control messages (abi/schema.h). */
static inline const pel_schema_descriptor_t* pel_schema_guidance_reference(void) {
  typedef pel_guidance_reference_t T;
  static const pel_field_descriptor_t fields[] = {
      PEL_FIELD_STAMP(T),
      PEL_FIELD(T, course_rad, PEL_FIELD_F64, "rad", "chi_d, clockwise from north"),
      PEL_FIELD(T, speed_mps, PEL_FIELD_F64, "m/s", "u_d"),
      PEL_FIELD(T, cross_track_m, PEL_FIELD_F64, "m", "positive = starboard of the path"),
      PEL_FIELD(T, along_track_m, PEL_FIELD_F64, "m", "along the current leg"),
      PEL_FIELD(T, leg, PEL_FIELD_U32, "", "active leg"),
      PEL_FIELD(T, finished, PEL_FIELD_U32, "", "1 after the last waypoint")};
  static const pel_schema_descriptor_t d =
      PEL_SCHEMA_DESCRIPTOR(T, PEL_SCHEMA_GUIDANCE_REFERENCE, PEL_SCHEMA_GUIDANCE_REFERENCE_VERSION,
                            fields, "desired course and speed");
  return &d;
}

static inline const pel_schema_descriptor_t* pel_schema_colav_command(void) {
  typedef pel_colav_command_t T;
  static const pel_field_descriptor_t fields[] = {
      PEL_FIELD_STAMP(T),
      PEL_FIELD(T, mode, PEL_FIELD_U32, "", "pel_colav_mode_t"),
      PEL_FIELD(T, active, PEL_FIELD_U32, "", "1 while an obstacle is in range"),
      PEL_FIELD(T, course_offset_rad, PEL_FIELD_F64, "rad", "chi_m, positive = starboard"),
      PEL_FIELD(T, speed_factor, PEL_FIELD_F64, "", "u_m"),
      PEL_FIELD(T, course_ref_rad, PEL_FIELD_F64, "rad", "in PEL_COLAV_REFERENCES mode"),
      PEL_FIELD(T, speed_ref_mps, PEL_FIELD_F64, "m/s", "in PEL_COLAV_REFERENCES mode"),
      PEL_FIELD(T, behaviour, PEL_FIELD_I32, "", "index into the diagnostics, -1 none")};
  static const pel_schema_descriptor_t d =
      PEL_SCHEMA_DESCRIPTOR(T, PEL_SCHEMA_COLAV_COMMAND, PEL_SCHEMA_COLAV_COMMAND_VERSION, fields,
                            "collision avoidance command");
  return &d;
}

static inline const pel_schema_descriptor_t* pel_schema_colav_diagnostics(void) {
  typedef pel_colav_behaviour_cost_t B;
  typedef pel_colav_obstacle_diag_t O;
  typedef pel_colav_diagnostics_t T;
  static const pel_field_descriptor_t behaviour[] = {
      PEL_FIELD(B, course_offset_rad, PEL_FIELD_F64, "rad", ""),
      PEL_FIELD(B, speed_factor, PEL_FIELD_F64, "", ""),
      PEL_FIELD(B, total, PEL_FIELD_F64, "", "H^k"),
      PEL_FIELD(B, collision, PEL_FIELD_F64, "", ""),
      PEL_FIELD(B, colregs, PEL_FIELD_F64, "", ""),
      PEL_FIELD(B, transitional, PEL_FIELD_F64, "", ""),
      PEL_FIELD(B, effort, PEL_FIELD_F64, "", "f"),
      PEL_FIELD(B, grounding, PEL_FIELD_F64, "", "g"),
      PEL_FIELD(B, worst_obstacle, PEL_FIELD_U64, "", "0 if none")};
  static const pel_field_descriptor_t obstacle[] = {
      PEL_FIELD(O, id, PEL_FIELD_U64, "", ""),
      PEL_FIELD(O, situation, PEL_FIELD_U32, "", "pel_colregs_situation_t"),
      PEL_FIELD(O, branches, PEL_FIELD_U32, "", ""),
      PEL_FIELD(O, range_m, PEL_FIELD_F64, "m", ""),
      PEL_FIELD(O, bearing_rad, PEL_FIELD_F64, "rad", "true, from own ship"),
      PEL_FIELD(O, cpa_m, PEL_FIELD_F64, "m", ""),
      PEL_FIELD(O, tcpa_s, PEL_FIELD_F64, "s", ""),
      PEL_FIELD(O, cost, PEL_FIELD_F64, "", ""),
      PEL_FIELD(O, loss_factor, PEL_FIELD_F64, "", "")};
  static const pel_field_descriptor_t fields[] = {
      PEL_FIELD_STAMP(T),
      PEL_FIELD(T, chosen, PEL_FIELD_I32, "", "index into behaviours"),
      PEL_FIELD(T, active, PEL_FIELD_U32, "", ""),
      PEL_FIELD(T, compute_time_s, PEL_FIELD_F64, "s", "wall time (not deterministic)"),
      PEL_FIELD_SPAN_OF(T, behaviours, B, behaviour, ""),
      PEL_FIELD_SPAN_OF(T, obstacles, O, obstacle, "")};
  static const pel_schema_descriptor_t d =
      PEL_SCHEMA_DESCRIPTOR(T, PEL_SCHEMA_COLAV_DIAGNOSTICS, PEL_SCHEMA_COLAV_DIAGNOSTICS_VERSION,
                            fields, "why collision avoidance chose what it chose");
  return &d;
}

static inline const pel_schema_descriptor_t* pel_schema_actuator_command(void) {
  typedef pel_actuator_command_t T;
  static const pel_field_descriptor_t fields[] = {
      PEL_FIELD_STAMP(T), PEL_FIELD(T, surge_force_n, PEL_FIELD_F64, "N", "tau_X, body x"),
      PEL_FIELD(T, sway_force_n, PEL_FIELD_F64, "N", "tau_Y, body y"),
      PEL_FIELD(T, yaw_moment_nm, PEL_FIELD_F64, "N*m", "tau_N, positive to starboard"),
      PEL_FIELD(T, rudder_rad, PEL_FIELD_F64, "rad", "equivalent rudder angle, else 0")};
  static const pel_schema_descriptor_t d =
      PEL_SCHEMA_DESCRIPTOR(T, PEL_SCHEMA_ACTUATOR_COMMAND, PEL_SCHEMA_ACTUATOR_COMMAND_VERSION,
                            fields, "forces for the vessel");
  return &d;
}

#ifdef __cplusplus
}
#endif
#endif
