/* SPDX-License-Identifier: Apache-2.0 */
/* pelorus.msg.Tracks/1 — a tracker's output after one scan.
 *
 * State and covariance in the NED frame of the graph origin, ordered
 * [north, east, v_north, v_east] (m, m/s). Terminated tracks appear exactly once
 * with status TERMINATED in the scan they end, so that consumers (the obstacle
 * manager) can tell a termination from a track that is merely not listed. */
#ifndef PELORUS_ABI_MSG_TRACKS_H
#define PELORUS_ABI_MSG_TRACKS_H
#include "../types.h"
#ifdef __cplusplus
extern "C" {
#endif

#define PEL_SCHEMA_TRACKS "pelorus.msg.Tracks"
#define PEL_SCHEMA_TRACKS_VERSION 1u

typedef enum pel_track_status {
  PEL_TRACK_PRELIMINARY = 0,
  PEL_TRACK_CONFIRMED = 1,
  PEL_TRACK_TERMINATED = 2
} pel_track_status_t;

typedef struct pel_track {
  uint64_t id;     /* never reused within a run */
  uint32_t status; /* pel_track_status_t */
  uint32_t reserved;
  double state[4];        /* north, east, v_north, v_east */
  double cov[16];         /* 4x4 row-major, same order as state */
  double existence;       /* IPDA existence probability 0..1 */
  double speed_mps;       /* |v| */
  double course_rad;      /* atan2(v_east, v_north) */
  int64_t first_stamp_ns; /* when the track was initiated */
  int64_t last_update_ns; /* time of the last associated plot */
  double length_m;        /* estimated extent, 0 if unknown */
} pel_track_t;

typedef struct pel_tracks {
  pel_header_t header;
  uint32_t scan;
  uint32_t reserved;
  pel_span_t tracks; /* of pel_track_t */
} pel_tracks_t;

#ifdef __cplusplus
}
#endif
#endif
