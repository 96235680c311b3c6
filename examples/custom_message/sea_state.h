/* SPDX-License-Identifier: Apache-2.0 */
/* com.example.msg.SeaState/1 and SeaStateStats/1 — message types the Pelorus
 * host does not know: a wave buoy's sea-state report and a running summary.
 *
 * Each type is a C struct starting with pel_header_t plus one descriptor table
 * (pelorus/abi/schema.h). Both plugin libraries include this header; the SDK
 * declares the types their ports use to the host when it loads them, and the
 * host records, exports and carries the messages from the descriptor alone.
 * NED frame of the graph origin, SI units, directions clockwise from north. */
#ifndef EXAMPLE_SEA_STATE_H
#define EXAMPLE_SEA_STATE_H
#include <pelorus/abi/schema.h>

#ifdef __cplusplus
extern "C" {
#endif

#define EXAMPLE_SCHEMA_SEA_STATE "com.example.msg.SeaState"
#define EXAMPLE_SCHEMA_SEA_STATE_STATS "com.example.msg.SeaStateStats"

typedef struct example_spectrum_bin {
  double frequency_hz;
  double density_m2s; /* wave energy density, m^2/Hz */
} example_spectrum_bin_t;

typedef struct example_sea_state {
  pel_header_t header;
  uint32_t sequence; /* report counter, from 1 */
  float quality;     /* 0..1, the buoy's own confidence */
  double significant_height_m;
  double peak_period_s;
  double direction_rad;  /* where the waves come from, clockwise from north */
  double position_ne[2]; /* buoy position, NED north/east of the graph origin, m */
  uint16_t station_id;
  uint16_t reserved;
  char station[20];    /* NUL-padded UTF-8 */
  pel_span_t spectrum; /* of example_spectrum_bin_t */
} example_sea_state_t;

typedef struct example_sea_state_stats {
  pel_header_t header;
  uint32_t reports;      /* SeaState messages received */
  uint32_t out_of_order; /* reports whose sequence did not follow the previous one */
  double max_height_m;   /* largest significant height so far */
  double mean_period_s;  /* mean peak period so far */
  double last_energy_m2; /* integral of the last spectrum (sum of density x bin width) */
} example_sea_state_stats_t;

static inline const pel_schema_descriptor_t* example_sea_state_schema(void) {
  typedef example_spectrum_bin_t B;
  typedef example_sea_state_t T;
  static const pel_field_descriptor_t bin[] = {
      PEL_FIELD(B, frequency_hz, PEL_FIELD_F64, "Hz", "centre of the bin"),
      PEL_FIELD(B, density_m2s, PEL_FIELD_F64, "m^2/Hz", "energy density")};
  static const pel_field_descriptor_t fields[] = {
      PEL_FIELD_STAMP(T),
      PEL_FIELD(T, sequence, PEL_FIELD_U32, "", "report counter, from 1"),
      PEL_FIELD(T, quality, PEL_FIELD_F32, "", "0..1"),
      PEL_FIELD(T, significant_height_m, PEL_FIELD_F64, "m", "H_s"),
      PEL_FIELD(T, peak_period_s, PEL_FIELD_F64, "s", "T_p"),
      PEL_FIELD(T, direction_rad, PEL_FIELD_F64, "rad", "coming from, clockwise from north"),
      PEL_FIELD_ARRAY(T, position_ne, PEL_FIELD_F64, "m", "NED north, east of the graph origin"),
      PEL_FIELD(T, station_id, PEL_FIELD_U16, "", ""),
      PEL_FIELD_CHARS(T, station, "station name"),
      PEL_FIELD_SPAN_OF(T, spectrum, B, bin, "wave spectrum")};
  static const pel_schema_descriptor_t d =
      PEL_SCHEMA_DESCRIPTOR(T, EXAMPLE_SCHEMA_SEA_STATE, 1u, fields, "a wave buoy's report");
  return &d;
}

static inline const pel_schema_descriptor_t* example_sea_state_stats_schema(void) {
  typedef example_sea_state_stats_t T;
  static const pel_field_descriptor_t fields[] = {
      PEL_FIELD_STAMP(T),
      PEL_FIELD(T, reports, PEL_FIELD_U32, "", "SeaState messages received"),
      PEL_FIELD(T, out_of_order, PEL_FIELD_U32, "", "sequence gaps"),
      PEL_FIELD(T, max_height_m, PEL_FIELD_F64, "m", "largest H_s so far"),
      PEL_FIELD(T, mean_period_s, PEL_FIELD_F64, "s", "mean T_p so far"),
      PEL_FIELD(T, last_energy_m2, PEL_FIELD_F64, "m^2", "integral of the last spectrum")};
  static const pel_schema_descriptor_t d = PEL_SCHEMA_DESCRIPTOR(
      T, EXAMPLE_SCHEMA_SEA_STATE_STATS, 1u, fields, "summary of the sea-state reports");
  return &d;
}

#ifdef __cplusplus
}
#include <pelorus/sdk/messages.hpp>
PEL_MESSAGE(example_sea_state_t, example_sea_state_schema)
PEL_MESSAGE(example_sea_state_stats_t, example_sea_state_stats_schema)
#endif
#endif
