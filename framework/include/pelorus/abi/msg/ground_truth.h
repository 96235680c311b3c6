/* SPDX-License-Identifier: Apache-2.0 */
/* pelorus.msg.GroundTruth/1 — the true state of every vessel in a simulation.
 *
 * Produced only by simulators; consumed by sensor simulators, evaluation and
 * graphs that bypass perception (configs/ground-truth.yaml). NED frame of the
 * graph origin, SI units, angles clockwise from north. */
#ifndef PELORUS_ABI_MSG_GROUND_TRUTH_H
#define PELORUS_ABI_MSG_GROUND_TRUTH_H
#include "../types.h"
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

#ifdef __cplusplus
}
#endif
#endif
