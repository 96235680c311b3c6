/* SPDX-License-Identifier: Apache-2.0 */
/* pelorus.msg.RadarSpokes/1, RadarPlots/1, RadarStatus/1 — radar data.
 *
 * RadarSpokes carries raw video as the radar sends it (a batch of spokes, e.g.
 * one Navico frame of 32 or a whole revolution), RadarPlots the detections a
 * plot extractor makes of it, RadarStatus what the radar reports about itself.
 * Spoke angles are relative to the bow (clockwise, radians); bearings of plots
 * are true (clockwise from north). Plot positions are NED of the graph origin. */
#ifndef PELORUS_ABI_MSG_RADAR_H
#define PELORUS_ABI_MSG_RADAR_H
#include "../schema.h"
#ifdef __cplusplus
extern "C" {
#endif

#define PEL_SCHEMA_RADAR_SPOKES "pelorus.msg.RadarSpokes"
#define PEL_SCHEMA_RADAR_SPOKES_VERSION 1u
#define PEL_SCHEMA_RADAR_PLOTS "pelorus.msg.RadarPlots"
#define PEL_SCHEMA_RADAR_PLOTS_VERSION 1u
#define PEL_SCHEMA_RADAR_STATUS "pelorus.msg.RadarStatus"
#define PEL_SCHEMA_RADAR_STATUS_VERSION 1u

enum { PEL_SPOKE_HEADING_VALID = 1u };

typedef struct pel_radar_spoke {
  int64_t stamp_ns;       /* time the spoke was received/rendered */
  double angle_rad;       /* antenna angle relative to the bow, [0, 2pi) */
  double bearing_rad;     /* true bearing if PEL_SPOKE_HEADING_VALID, else = angle */
  double range_m;         /* range of the far edge of the last sample */
  uint32_t angle_index;   /* raw angle, 0 .. spokes_per_revolution-1 */
  uint32_t flags;         /* PEL_SPOKE_* */
  uint32_t sample_offset; /* index of this spoke's first sample in `samples` */
  uint32_t sample_count;  /* samples of this spoke */
} pel_radar_spoke_t;

typedef struct pel_radar_spokes {
  pel_header_t header;
  uint32_t radar_type; /* 0 unknown, 1 BR24, 2 3G, 3 4G, 4 HALO */
  uint32_t spokes_per_revolution;
  uint32_t sample_bits; /* bits of the original samples (4 for Navico) */
  uint32_t revolution;  /* counter, increments when the angle wraps */
  pel_span_t spokes;    /* of pel_radar_spoke_t */
  pel_span_t samples;   /* of uint8_t intensities, 0..255 (4-bit values scaled x17) */
} pel_radar_spokes_t;

typedef struct pel_radar_plot {
  int64_t stamp_ns;     /* time of the measurement */
  double range_m;       /* polar measurement from the antenna */
  double bearing_rad;   /* true bearing, clockwise from north */
  double sigma_range_m; /* 1-sigma polar noise of this plot */
  double sigma_bearing_rad;
  double north_m; /* converted Cartesian position, NED of the graph origin */
  double east_m;
  double cov_ne[4];      /* converted 2x2 covariance [nn, ne, en, ee], m^2 */
  double sensor_north_m; /* antenna position at stamp_ns */
  double sensor_east_m;
  double extent_range_m; /* size of the echo along the beam */
  double extent_cross_m; /* size of the echo across the beam */
  double amplitude;      /* mean intensity 0..1 */
  uint32_t cells;        /* number of cells in the blob */
  uint32_t flags;        /* reserved */
} pel_radar_plot_t;

typedef struct pel_radar_plots {
  pel_header_t header; /* stamp = end of the scan */
  uint32_t scan;       /* scan counter */
  uint32_t reserved;
  double scan_period_s; /* nominal revolution time */
  double max_range_m;   /* coverage of this scan */
  pel_span_t plots;     /* of pel_radar_plot_t */
} pel_radar_plots_t;

typedef struct pel_radar_status {
  pel_header_t header;
  uint32_t radar_type;            /* as in RadarSpokes */
  uint32_t power_state;           /* 0 unknown, 1 off, 2 standby, 3 transmit, 4 warming up */
  double range_m;                 /* current range setting */
  int32_t gain;                   /* 0..255, -1 = auto */
  int32_t sea_clutter;            /* 0..255, -1 = auto */
  int32_t rain_clutter;           /* 0..255 */
  int32_t interference_rejection; /* 0..3 */
  uint32_t datagrams_ok;
  uint32_t datagrams_rejected;
  char serial[24];
} pel_radar_status_t;

/* The descriptors of pelorus.msg.RadarSpokes/1, RadarPlots/1, RadarStatus/1 (abi/schema.h). */
static inline const pel_schema_descriptor_t* pel_schema_radar_spokes(void) {
  typedef pel_radar_spoke_t S;
  typedef pel_radar_spokes_t T;
  static const pel_field_descriptor_t spoke[] = {
      PEL_FIELD(S, stamp_ns, PEL_FIELD_I64, "ns", "time the spoke was received"),
      PEL_FIELD(S, angle_rad, PEL_FIELD_F64, "rad", "antenna angle from the bow, clockwise"),
      PEL_FIELD(S, bearing_rad, PEL_FIELD_F64, "rad", "true bearing if heading valid"),
      PEL_FIELD(S, range_m, PEL_FIELD_F64, "m", "far edge of the last sample"),
      PEL_FIELD(S, angle_index, PEL_FIELD_U32, "", "raw angle"),
      PEL_FIELD(S, flags, PEL_FIELD_U32, "", "PEL_SPOKE_* bits"),
      PEL_FIELD(S, sample_offset, PEL_FIELD_U32, "", "first sample in `samples`"),
      PEL_FIELD(S, sample_count, PEL_FIELD_U32, "", "")};
  static const pel_field_descriptor_t fields[] = {
      PEL_FIELD_STAMP(T),
      PEL_FIELD(T, radar_type, PEL_FIELD_U32, "", "0 unknown, 1 BR24, 2 3G, 3 4G, 4 HALO"),
      PEL_FIELD(T, spokes_per_revolution, PEL_FIELD_U32, "", ""),
      PEL_FIELD(T, sample_bits, PEL_FIELD_U32, "", "bits of the original samples"),
      PEL_FIELD(T, revolution, PEL_FIELD_U32, "", "increments when the angle wraps"),
      PEL_FIELD_SPAN_OF(T, spokes, S, spoke, ""),
      PEL_FIELD_BYTES(T, samples, "intensities 0..255")};
  static const pel_schema_descriptor_t d = PEL_SCHEMA_DESCRIPTOR(
      T, PEL_SCHEMA_RADAR_SPOKES, PEL_SCHEMA_RADAR_SPOKES_VERSION, fields, "raw radar video");
  return &d;
}

static inline const pel_schema_descriptor_t* pel_schema_radar_plots(void) {
  typedef pel_radar_plot_t P;
  typedef pel_radar_plots_t T;
  static const pel_field_descriptor_t plot[] = {
      PEL_FIELD(P, stamp_ns, PEL_FIELD_I64, "ns", "time of the measurement"),
      PEL_FIELD(P, range_m, PEL_FIELD_F64, "m", "from the antenna"),
      PEL_FIELD(P, bearing_rad, PEL_FIELD_F64, "rad", "true, clockwise from north"),
      PEL_FIELD(P, sigma_range_m, PEL_FIELD_F64, "m", "1-sigma"),
      PEL_FIELD(P, sigma_bearing_rad, PEL_FIELD_F64, "rad", "1-sigma"),
      PEL_FIELD(P, north_m, PEL_FIELD_F64, "m", "NED of the graph origin"),
      PEL_FIELD(P, east_m, PEL_FIELD_F64, "m", "NED of the graph origin"),
      PEL_FIELD_ARRAY(P, cov_ne, PEL_FIELD_F64, "m^2", "2x2 [nn, ne, en, ee]"),
      PEL_FIELD(P, sensor_north_m, PEL_FIELD_F64, "m", "antenna position, NED"),
      PEL_FIELD(P, sensor_east_m, PEL_FIELD_F64, "m", "antenna position, NED"),
      PEL_FIELD(P, extent_range_m, PEL_FIELD_F64, "m", "along the beam"),
      PEL_FIELD(P, extent_cross_m, PEL_FIELD_F64, "m", "across the beam"),
      PEL_FIELD(P, amplitude, PEL_FIELD_F64, "", "mean intensity 0..1"),
      PEL_FIELD(P, cells, PEL_FIELD_U32, "", "cells in the blob")};
  static const pel_field_descriptor_t fields[] = {
      PEL_FIELD_STAMP(T), PEL_FIELD(T, scan, PEL_FIELD_U32, "", "scan counter"),
      PEL_FIELD(T, scan_period_s, PEL_FIELD_F64, "s", "nominal revolution time"),
      PEL_FIELD(T, max_range_m, PEL_FIELD_F64, "m", "coverage of this scan"),
      PEL_FIELD_SPAN_OF(T, plots, P, plot, "")};
  static const pel_schema_descriptor_t d = PEL_SCHEMA_DESCRIPTOR(
      T, PEL_SCHEMA_RADAR_PLOTS, PEL_SCHEMA_RADAR_PLOTS_VERSION, fields, "radar detections");
  return &d;
}

static inline const pel_schema_descriptor_t* pel_schema_radar_status(void) {
  typedef pel_radar_status_t T;
  static const pel_field_descriptor_t fields[] = {
      PEL_FIELD_STAMP(T),
      PEL_FIELD(T, radar_type, PEL_FIELD_U32, "", "as in RadarSpokes"),
      PEL_FIELD(T, power_state, PEL_FIELD_U32, "", "0 unknown, 1 off, 2 standby, 3 transmit"),
      PEL_FIELD(T, range_m, PEL_FIELD_F64, "m", "range setting"),
      PEL_FIELD(T, gain, PEL_FIELD_I32, "", "0..255, -1 auto"),
      PEL_FIELD(T, sea_clutter, PEL_FIELD_I32, "", "0..255, -1 auto"),
      PEL_FIELD(T, rain_clutter, PEL_FIELD_I32, "", "0..255"),
      PEL_FIELD(T, interference_rejection, PEL_FIELD_I32, "", "0..3"),
      PEL_FIELD(T, datagrams_ok, PEL_FIELD_U32, "", ""),
      PEL_FIELD(T, datagrams_rejected, PEL_FIELD_U32, "", ""),
      PEL_FIELD_CHARS(T, serial, "")};
  static const pel_schema_descriptor_t d = PEL_SCHEMA_DESCRIPTOR(
      T, PEL_SCHEMA_RADAR_STATUS, PEL_SCHEMA_RADAR_STATUS_VERSION, fields, "radar status");
  return &d;
}

#ifdef __cplusplus
}
#endif
#endif
