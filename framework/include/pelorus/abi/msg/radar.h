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
#include "../types.h"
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

#ifdef __cplusplus
}
#endif
#endif
