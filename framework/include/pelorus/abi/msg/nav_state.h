/* SPDX-License-Identifier: Apache-2.0 */
/* pelorus.msg.NavState/1 — the own ship's navigation solution.
 *
 * Produced by a navigation source (GNSS/compass driver, NMEA input, simulator)
 * and consumed by guidance, control, tracking and collision avoidance.
 * Position is in the local NED frame of the graph's origin (north, east in
 * metres); velocities are body-fixed (surge, sway) plus course/speed over
 * ground. Angles in radians, heading and course clockwise from true north in
 * [-pi, pi). */
#ifndef PELORUS_ABI_MSG_NAV_STATE_H
#define PELORUS_ABI_MSG_NAV_STATE_H
#include "../schema.h"
#ifdef __cplusplus
extern "C" {
#endif

#define PEL_SCHEMA_NAV_STATE "pelorus.msg.NavState"
#define PEL_SCHEMA_NAV_STATE_VERSION 1u

enum {
  PEL_NAV_VALID_POSITION = 1u,
  PEL_NAV_VALID_HEADING = 2u,
  PEL_NAV_VALID_VELOCITY = 4u,
  PEL_NAV_VALID_LATLON = 8u
};

typedef struct pel_nav_state {
  pel_header_t header;
  uint32_t valid; /* PEL_NAV_VALID_* bits */
  uint32_t reserved;
  double north_m; /* NED position relative to the graph origin */
  double east_m;
  double heading_rad;    /* psi, bow direction, clockwise from north */
  double surge_mps;      /* u, body x (forward) velocity relative to ground */
  double sway_mps;       /* v, body y (starboard) velocity relative to ground */
  double yaw_rate_radps; /* r, positive turning to starboard */
  double course_rad;     /* chi, course over ground, clockwise from north */
  double speed_mps;      /* U, speed over ground */
  double lat_rad;        /* WGS-84, valid if PEL_NAV_VALID_LATLON */
  double lon_rad;
} pel_nav_state_t;

/* The descriptor of pelorus.msg.NavState/1 (abi/schema.h). */
static inline const pel_schema_descriptor_t* pel_schema_nav_state(void) {
  typedef pel_nav_state_t T;
  static const pel_field_descriptor_t fields[] = {
      PEL_FIELD_STAMP(T),
      PEL_FIELD(T, valid, PEL_FIELD_U32, "", "PEL_NAV_VALID_* bits"),
      PEL_FIELD(T, north_m, PEL_FIELD_F64, "m", "NED north of the graph origin"),
      PEL_FIELD(T, east_m, PEL_FIELD_F64, "m", "NED east of the graph origin"),
      PEL_FIELD(T, heading_rad, PEL_FIELD_F64, "rad", "bow direction, clockwise from north"),
      PEL_FIELD(T, surge_mps, PEL_FIELD_F64, "m/s", "body x (forward) velocity over ground"),
      PEL_FIELD(T, sway_mps, PEL_FIELD_F64, "m/s", "body y (starboard) velocity over ground"),
      PEL_FIELD(T, yaw_rate_radps, PEL_FIELD_F64, "rad/s", "positive turning to starboard"),
      PEL_FIELD(T, course_rad, PEL_FIELD_F64, "rad", "course over ground, clockwise from north"),
      PEL_FIELD(T, speed_mps, PEL_FIELD_F64, "m/s", "speed over ground"),
      PEL_FIELD(T, lat_rad, PEL_FIELD_F64, "rad", "WGS-84, if PEL_NAV_VALID_LATLON"),
      PEL_FIELD(T, lon_rad, PEL_FIELD_F64, "rad", "WGS-84, if PEL_NAV_VALID_LATLON")};
  static const pel_schema_descriptor_t d = PEL_SCHEMA_DESCRIPTOR(
      T, PEL_SCHEMA_NAV_STATE, PEL_SCHEMA_NAV_STATE_VERSION, fields, "own ship navigation");
  return &d;
}

#ifdef __cplusplus
}
#endif
#endif
