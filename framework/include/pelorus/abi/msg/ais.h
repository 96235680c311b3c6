/* SPDX-License-Identifier: Apache-2.0 */
/* pelorus.msg.AisTargets/1 — vessels reported over AIS.
 *
 * Produced by an AIS/NMEA input node; consumed by the obstacle manager as a
 * second obstacle source. Positions WGS-84 plus NED of the graph origin;
 * course/heading true, radians; dimensions from message 5/19/24. */
#ifndef PELORUS_ABI_MSG_AIS_H
#define PELORUS_ABI_MSG_AIS_H
#include "../schema.h"
#ifdef __cplusplus
extern "C" {
#endif

#define PEL_SCHEMA_AIS_TARGETS "pelorus.msg.AisTargets"
#define PEL_SCHEMA_AIS_TARGETS_VERSION 1u

enum {
  PEL_AIS_HAS_HEADING = 1u,
  PEL_AIS_HAS_DIMENSIONS = 2u,
  PEL_AIS_HAS_COURSE = 4u,
  PEL_AIS_HAS_SPEED = 8u
};

typedef struct pel_ais_target {
  uint32_t mmsi;
  uint32_t flags;          /* PEL_AIS_HAS_* */
  int64_t report_stamp_ns; /* when the position was reported (received) */
  double lat_rad;
  double lon_rad;
  double north_m;
  double east_m;
  double sog_mps;
  double cog_rad;
  double heading_rad;
  double to_bow_m;
  double to_stern_m;
  double to_port_m;
  double to_starboard_m;
  uint32_t msg_type; /* last position message type */
  uint32_t nav_status;
  char name[24];
} pel_ais_target_t;

typedef struct pel_ais_targets {
  pel_header_t header;
  pel_span_t targets; /* of pel_ais_target_t */
} pel_ais_targets_t;

/* The descriptor of pelorus.msg.AisTargets/1 (abi/schema.h). */
static inline const pel_schema_descriptor_t* pel_schema_ais_targets(void) {
  typedef pel_ais_target_t A;
  typedef pel_ais_targets_t T;
  static const pel_field_descriptor_t target[] = {
      PEL_FIELD(A, mmsi, PEL_FIELD_U32, "", ""),
      PEL_FIELD(A, flags, PEL_FIELD_U32, "", "PEL_AIS_HAS_* bits"),
      PEL_FIELD(A, report_stamp_ns, PEL_FIELD_I64, "ns", "when the position was received"),
      PEL_FIELD(A, lat_rad, PEL_FIELD_F64, "rad", "WGS-84"),
      PEL_FIELD(A, lon_rad, PEL_FIELD_F64, "rad", "WGS-84"),
      PEL_FIELD(A, north_m, PEL_FIELD_F64, "m", "NED of the graph origin"),
      PEL_FIELD(A, east_m, PEL_FIELD_F64, "m", "NED of the graph origin"),
      PEL_FIELD(A, sog_mps, PEL_FIELD_F64, "m/s", "speed over ground"),
      PEL_FIELD(A, cog_rad, PEL_FIELD_F64, "rad", "course over ground, true"),
      PEL_FIELD(A, heading_rad, PEL_FIELD_F64, "rad", "true"),
      PEL_FIELD(A, to_bow_m, PEL_FIELD_F64, "m", ""),
      PEL_FIELD(A, to_stern_m, PEL_FIELD_F64, "m", ""),
      PEL_FIELD(A, to_port_m, PEL_FIELD_F64, "m", ""),
      PEL_FIELD(A, to_starboard_m, PEL_FIELD_F64, "m", ""),
      PEL_FIELD(A, msg_type, PEL_FIELD_U32, "", "last position message type"),
      PEL_FIELD(A, nav_status, PEL_FIELD_U32, "", ""),
      PEL_FIELD_CHARS(A, name, "")};
  static const pel_field_descriptor_t fields[] = {PEL_FIELD_STAMP(T),
                                                  PEL_FIELD_SPAN_OF(T, targets, A, target, "")};
  static const pel_schema_descriptor_t d = PEL_SCHEMA_DESCRIPTOR(
      T, PEL_SCHEMA_AIS_TARGETS, PEL_SCHEMA_AIS_TARGETS_VERSION, fields, "vessels reported by AIS");
  return &d;
}

#ifdef __cplusplus
}
#endif
#endif
