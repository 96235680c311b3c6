/* SPDX-License-Identifier: Apache-2.0 */
/* pelorus.msg.Tracks/1 — a tracker's output after one scan.
 *
 * State and covariance in the NED frame of the graph origin, ordered
 * [north, east, v_north, v_east] (m, m/s). Terminated tracks appear exactly once
 * with status TERMINATED in the scan they end, so that consumers (the obstacle
 * manager) can tell a termination from a track that is merely not listed. */
#ifndef PELORUS_ABI_MSG_TRACKS_H
#define PELORUS_ABI_MSG_TRACKS_H
#include "../schema.h"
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

/* The descriptor of pelorus.msg.Tracks/1 (abi/schema.h). */
static inline const pel_schema_descriptor_t* pel_schema_tracks(void) {
  typedef pel_track_t R;
  typedef pel_tracks_t T;
  static const pel_field_descriptor_t track[] = {
      PEL_FIELD(R, id, PEL_FIELD_U64, "", "never reused within a run"),
      PEL_FIELD(R, status, PEL_FIELD_U32, "", "pel_track_status_t"),
      PEL_FIELD_ARRAY(R, state, PEL_FIELD_F64, "m, m/s", "NED [north, east, v_north, v_east]"),
      PEL_FIELD_ARRAY(R, cov, PEL_FIELD_F64, "", "4x4 row-major, order of state"),
      PEL_FIELD(R, existence, PEL_FIELD_F64, "", "existence probability 0..1"),
      PEL_FIELD(R, speed_mps, PEL_FIELD_F64, "m/s", ""),
      PEL_FIELD(R, course_rad, PEL_FIELD_F64, "rad", "clockwise from north"),
      PEL_FIELD(R, first_stamp_ns, PEL_FIELD_I64, "ns", "initiation"),
      PEL_FIELD(R, last_update_ns, PEL_FIELD_I64, "ns", "last associated plot"),
      PEL_FIELD(R, length_m, PEL_FIELD_F64, "m", "0 if unknown")};
  static const pel_field_descriptor_t fields[] = {PEL_FIELD_STAMP(T),
                                                  PEL_FIELD(T, scan, PEL_FIELD_U32, "", ""),
                                                  PEL_FIELD_SPAN_OF(T, tracks, R, track, "")};
  static const pel_schema_descriptor_t d = PEL_SCHEMA_DESCRIPTOR(
      T, PEL_SCHEMA_TRACKS, PEL_SCHEMA_TRACKS_VERSION, fields, "a tracker's output after a scan");
  return &d;
}

#ifdef __cplusplus
}
#endif
#endif
