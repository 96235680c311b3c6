/* SPDX-License-Identifier: Apache-2.0 */
/* pelorus.msg.GroundTruth/1 — the true state of every vessel in a simulation.
 *
 * Produced only by simulators; consumed by sensor simulators, evaluation and
 * graphs that bypass perception (configs/ground-truth.yaml). NED frame of the
 * graph origin, SI units, angles clockwise from north. */
#ifndef PELORUS_ABI_MSG_GROUND_TRUTH_H
#define PELORUS_ABI_MSG_GROUND_TRUTH_H
#include "../schema.h"
#ifdef __cplusplus
extern "C" {
#endif

#define PEL_SCHEMA_GROUND_TRUTH "pelorus.msg.GroundTruth"
#define PEL_SCHEMA_GROUND_TRUTH_VERSION 1u

enum { PEL_VESSEL_OWN_SHIP = 1u, PEL_VESSEL_COOPERATING = 2u };

typedef struct pel_vessel_truth {
  uint32_t id;    /* stable per vessel for the whole run; own ship is 0 */
  uint32_t flags; /* PEL_VESSEL_* bits */
  double north_m;
  double east_m;
  double heading_rad;
  double course_rad;
  double speed_mps; /* over ground */
  double v_north_mps;
  double v_east_mps;
  double yaw_rate_radps;
  double length_m;
  double width_m;
  char name[32]; /* NUL-terminated, UTF-8 */
} pel_vessel_truth_t;

typedef struct pel_ground_truth {
  pel_header_t header;
  pel_span_t vessels; /* of pel_vessel_truth_t */
} pel_ground_truth_t;

/* The descriptor of pelorus.msg.GroundTruth/1 (abi/schema.h). */
static inline const pel_schema_descriptor_t* pel_schema_ground_truth(void) {
  typedef pel_vessel_truth_t V;
  typedef pel_ground_truth_t T;
  static const pel_field_descriptor_t vessel[] = {
      PEL_FIELD(V, id, PEL_FIELD_U32, "", "stable per vessel, own ship 0"),
      PEL_FIELD(V, flags, PEL_FIELD_U32, "", "PEL_VESSEL_* bits"),
      PEL_FIELD(V, north_m, PEL_FIELD_F64, "m", "NED of the graph origin"),
      PEL_FIELD(V, east_m, PEL_FIELD_F64, "m", "NED of the graph origin"),
      PEL_FIELD(V, heading_rad, PEL_FIELD_F64, "rad", "clockwise from north"),
      PEL_FIELD(V, course_rad, PEL_FIELD_F64, "rad", "over ground, clockwise from north"),
      PEL_FIELD(V, speed_mps, PEL_FIELD_F64, "m/s", "over ground"),
      PEL_FIELD(V, v_north_mps, PEL_FIELD_F64, "m/s", "NED"),
      PEL_FIELD(V, v_east_mps, PEL_FIELD_F64, "m/s", "NED"),
      PEL_FIELD(V, yaw_rate_radps, PEL_FIELD_F64, "rad/s", "positive to starboard"),
      PEL_FIELD(V, length_m, PEL_FIELD_F64, "m", ""),
      PEL_FIELD(V, width_m, PEL_FIELD_F64, "m", ""),
      PEL_FIELD_CHARS(V, name, "")};
  static const pel_field_descriptor_t fields[] = {
      PEL_FIELD_STAMP(T), PEL_FIELD_SPAN_OF(T, vessels, V, vessel, "every vessel")};
  static const pel_schema_descriptor_t d =
      PEL_SCHEMA_DESCRIPTOR(T, PEL_SCHEMA_GROUND_TRUTH, PEL_SCHEMA_GROUND_TRUTH_VERSION, fields,
                            "true state of every vessel in a simulation");
  return &d;
}

#ifdef __cplusplus
}
#endif
#endif
