/* SPDX-License-Identifier: Apache-2.0 */
/* pelorus.msg.Obstacles/1 — the obstacle manager's list for collision avoidance.
 *
 * Kept separately from the tracker's list (paper Section III-E): each obstacle
 * carries its filtered kinematics, their uncertainty and how long its source
 * track has been alive or lost. NED of the graph origin, SI units, course
 * clockwise from north. */
#ifndef PELORUS_ABI_MSG_OBSTACLES_H
#define PELORUS_ABI_MSG_OBSTACLES_H
#include "../schema.h"
#ifdef __cplusplus
extern "C" {
#endif

#define PEL_SCHEMA_OBSTACLES "pelorus.msg.Obstacles"
#define PEL_SCHEMA_OBSTACLES_VERSION 1u

typedef enum pel_obstacle_status {
  PEL_OBSTACLE_TRACKED = 0, /* source track alive */
  PEL_OBSTACLE_LOST = 1     /* source track terminated, predicted open loop */
} pel_obstacle_status_t;

enum { PEL_OBSTACLE_SRC_TRACK = 1u, PEL_OBSTACLE_SRC_TRUTH = 2u, PEL_OBSTACLE_SRC_AIS = 4u };

typedef struct pel_obstacle {
  uint64_t id;     /* obstacle id (= source track id for radar tracks) */
  uint32_t status; /* pel_obstacle_status_t */
  uint32_t source; /* PEL_OBSTACLE_SRC_* bits */
  double north_m;
  double east_m;
  double v_north_mps;
  double v_east_mps;
  double speed_mps;
  double course_rad;
  double sigma_speed_mps;  /* 1-sigma of speed */
  double sigma_course_rad; /* 1-sigma of course */
  double cov[16];          /* 4x4 [north, east, v_north, v_east] */
  double length_m;         /* L_i */
  double width_m;
  double age_s;       /* time since the source track started */
  double time_lost_s; /* t_lost, 0 while tracked */
  double loss_factor; /* l_i of eq. (4), 1 while tracked */
  uint32_t mmsi;      /* 0 unless associated with AIS */
  uint32_t reserved;
} pel_obstacle_t;

typedef struct pel_obstacles {
  pel_header_t header;
  pel_span_t obstacles; /* of pel_obstacle_t */
} pel_obstacles_t;

/* The descriptor of pelorus.msg.Obstacles/1 (abi/schema.h). */
static inline const pel_schema_descriptor_t* pel_schema_obstacles(void) {
  typedef pel_obstacle_t O;
  typedef pel_obstacles_t T;
  static const pel_field_descriptor_t obstacle[] = {
      PEL_FIELD(O, id, PEL_FIELD_U64, "", "= source track id for radar tracks"),
      PEL_FIELD(O, status, PEL_FIELD_U32, "", "pel_obstacle_status_t"),
      PEL_FIELD(O, source, PEL_FIELD_U32, "", "PEL_OBSTACLE_SRC_* bits"),
      PEL_FIELD(O, north_m, PEL_FIELD_F64, "m", "NED of the graph origin"),
      PEL_FIELD(O, east_m, PEL_FIELD_F64, "m", "NED of the graph origin"),
      PEL_FIELD(O, v_north_mps, PEL_FIELD_F64, "m/s", "NED"),
      PEL_FIELD(O, v_east_mps, PEL_FIELD_F64, "m/s", "NED"),
      PEL_FIELD(O, speed_mps, PEL_FIELD_F64, "m/s", ""),
      PEL_FIELD(O, course_rad, PEL_FIELD_F64, "rad", "clockwise from north"),
      PEL_FIELD(O, sigma_speed_mps, PEL_FIELD_F64, "m/s", "1-sigma"),
      PEL_FIELD(O, sigma_course_rad, PEL_FIELD_F64, "rad", "1-sigma"),
      PEL_FIELD_ARRAY(O, cov, PEL_FIELD_F64, "", "4x4 [north, east, v_north, v_east]"),
      PEL_FIELD(O, length_m, PEL_FIELD_F64, "m", ""),
      PEL_FIELD(O, width_m, PEL_FIELD_F64, "m", ""),
      PEL_FIELD(O, age_s, PEL_FIELD_F64, "s", "since the source track started"),
      PEL_FIELD(O, time_lost_s, PEL_FIELD_F64, "s", "0 while tracked"),
      PEL_FIELD(O, loss_factor, PEL_FIELD_F64, "", "1 while tracked"),
      PEL_FIELD(O, mmsi, PEL_FIELD_U32, "", "0 unless associated with AIS")};
  static const pel_field_descriptor_t fields[] = {PEL_FIELD_STAMP(T),
                                                  PEL_FIELD_SPAN_OF(T, obstacles, O, obstacle, "")};
  static const pel_schema_descriptor_t d =
      PEL_SCHEMA_DESCRIPTOR(T, PEL_SCHEMA_OBSTACLES, PEL_SCHEMA_OBSTACLES_VERSION, fields,
                            "obstacles for collision avoidance");
  return &d;
}

#ifdef __cplusplus
}
#endif
#endif
