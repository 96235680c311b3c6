/* SPDX-License-Identifier: Apache-2.0 */
/* pelorus.msg.AisTargets/1 — vessels reported over AIS.
 *
 * Produced by an AIS/NMEA input node; consumed by the obstacle manager as a
 * second obstacle source. Positions WGS-84 plus NED of the graph origin;
 * course/heading true, radians; dimensions from message 5/19/24. */
#ifndef PELORUS_ABI_MSG_AIS_H
#define PELORUS_ABI_MSG_AIS_H
#include "../types.h"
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

#ifdef __cplusplus
}
#endif
#endif
