// Plot extraction: radar spokes of one revolution -> point measurements ("plots") in NED.
//
// Pipeline per spoke: main-bang blanking, cell-wise detection (fixed threshold, cell-averaging
// CFAR or ordered-statistic CFAR along range), land masking against chart polygons, then runs of
// detected cells are joined 8-connected with the previous spoke (and across the 0/2047 seam at
// the end of the revolution). Each connected component becomes one plot: intensity-weighted
// range and circular-mean bearing, its extent along and across the beam, and the polar
// measurement noise of the paper (sigma_r 20 m, sigma_theta 2.3 deg) converted to a Cartesian
// covariance (tracking-radar.md 1.3). Each spoke carries the own-ship pose at its own time, so
// motion during the revolution is compensated per spoke.
//
// Doppler (HALO): spokes whose samples carry Doppler codes (SpokeData::doppler) give each plot a
// Doppler class from its cells: approaching / receding when at least doppler_min_fraction of
// its cells are so marked (majority wins), else static. With doppler_split, marked and unmarked
// cells never join one blob, so a moving boat alongside a quay or inside clutter becomes a plot
// of its own; doppler_keep can then drop the static (land, clutter, moored) or the moving plots.
#pragma once

#include <cstdint>
#include <numbers>
#include <vector>

#include "pelorus/radar_simrad/geometry.hpp"
#include "pelorus/radar_simrad/halo.hpp"

namespace pelorus::radar_simrad {

struct ExtractorConfig {
  enum class Detector { kThreshold, kCaCfar, kOsCfar };
  Detector detector = Detector::kCaCfar;
  // All intensities are on the 0..255 scale of RadarSpokes (4-bit level x 17).
  int threshold = 8 * 17;  // fixed threshold, and the floor every CFAR detection must pass
  // CFAR windows are given in metres so that an extended target (a ship is tens of cells long
  // at short range settings) does not mask itself; at least the given number of cells is used.
  double cfar_guard_m = 60;
  double cfar_train_m = 200;
  int cfar_guard = 2;  // minimum guard cells on each side
  int cfar_train = 8;  // minimum training cells on each side
  // The video is log-compressed, so the natural CFAR is additive: x > scale * noise + offset
  // with scale 1.
  double cfar_scale = 1.0;
  double cfar_offset = 5 * 17;
  double os_rank = 0.75;    // OS-CFAR: quantile of the training cells
  double min_range_m = 40;  // main-bang blanking
  uint32_t min_cells = 3;
  uint32_t max_cells = 50000;
  // Longer echoes along the beam are land or clutter banks, not vessels. Across the beam every
  // strong echo is smeared over the beam width, so that extent says nothing about the object.
  double max_extent_range_m = 500;
  uint32_t max_spoke_gap = 2;  // consecutive spoke indices may differ by this much and connect
  double sigma_range_m = 20.0;
  double sigma_bearing_rad = 2.3 * std::numbers::pi / 180.0;
  double cov_floor_m2 = 0.0;
  std::vector<Polygon> land;  // cells inside are masked
  // Land echoes spill outside their polygon: by the beam's smear across (angular) and the pulse
  // and chart error (metric). Cells within either margin of land are masked too.
  double land_margin_m = 30.0;
  double land_margin_rad = 3.0 * std::numbers::pi / 180.0;
  // Charts with more vertices than this are masked through a LandRaster of land_raster_cell_m
  // cells (a real coastline: per-cell lookups instead of per-edge loops for every detection);
  // smaller ones exactly, polygon by polygon.
  size_t land_raster_min_vertices = 1000;
  double land_raster_cell_m = 5.0;
  // Doppler (used only on spokes with SpokeData::doppler != kOff).
  bool doppler_split = false;
  enum class DopplerKeep { kAll, kMoving, kStatic };
  DopplerKeep doppler_keep = DopplerKeep::kAll;
  double doppler_min_fraction = 0.3;
};

struct SpokeData {
  int64_t stamp_ns = 0;
  uint32_t index = 0;      // 0..spokes_per_rev-1
  double bearing_rad = 0;  // true bearing of the beam
  double range_m = 0;      // far edge of the last sample
  const uint8_t* samples = nullptr;
  uint32_t count = 0;
  Pose pose;  // antenna pose at stamp_ns
  // The samples carry HALO Doppler codes (0..255 scale: 255 approaching, 238 receding in kBoth).
  DopplerMode doppler = DopplerMode::kOff;
  uint16_t doppler_speed_cms = 0;  // the radar's threshold: the radial speed bound of a class
};

struct Plot {
  int64_t stamp_ns = 0;
  double range_m = 0, bearing_rad = 0;
  double sigma_range_m = 0, sigma_bearing_rad = 0;
  double north_m = 0, east_m = 0;
  double cov_ne[4] = {0, 0, 0, 0};
  double sensor_north_m = 0, sensor_east_m = 0;
  double extent_range_m = 0, extent_cross_m = 0;
  double amplitude = 0;  // mean intensity 0..1
  uint32_t cells = 0;
  uint32_t flags = 0;  // kPlotFlag* (halo.hpp): Doppler class, guard zone, speed bound
  DopplerClass doppler() const {
    return (flags & kPlotFlagApproaching) ? DopplerClass::kApproaching
           : (flags & kPlotFlagReceding)  ? DopplerClass::kReceding
                                          : DopplerClass::kNone;
  }
};

class PlotExtractor {
 public:
  explicit PlotExtractor(ExtractorConfig cfg = {}, uint32_t spokes_per_rev = 2048);
  const ExtractorConfig& config() const { return cfg_; }
  void add_spoke(const SpokeData& s);
  // Closes the revolution (joins across the seam) and returns its plots, sorted by bearing.
  std::vector<Plot> finish_revolution();
  uint64_t spokes_in_revolution() const { return spokes_; }
  uint64_t detections_in_revolution() const { return hits_; }

 private:
  struct Run {
    uint32_t b, e;  // cells [b, e)
    uint32_t blob;
    uint8_t moving = 0;  // doppler_split: runs of marked and unmarked cells do not connect
  };
  struct Blob {
    uint32_t parent;
    double w = 0, wr = 0, ws = 0, wc = 0, wt = 0, wn = 0, we = 0;
    double r_min = 1e18, r_max = 0;
    double ref = 0, dmin = 0, dmax = 0;  // bearing span relative to ref
    double cell_m = 0;
    uint32_t cells = 0;
    uint32_t approaching = 0, receding = 0;
    bool doppler = false;  // some spoke of the blob carried Doppler codes
    uint16_t speed_cms = 0;
  };
  uint32_t find(uint32_t i);
  void unite(uint32_t a, uint32_t b);
  void detect(const SpokeData& s);
  void connect(const std::vector<Run>& prev, std::vector<Run>& cur);
  bool on_land(const Pose& pose, double r, double b, double c, double sn) const;

  ExtractorConfig cfg_;
  LandRaster raster_;
  uint32_t n_spokes_;
  std::vector<Blob> blobs_;
  std::vector<Run> prev_runs_, cur_runs_, first_runs_;
  uint32_t prev_index_ = 0, first_index_ = 0;
  double prev_range_ = 0, first_range_ = 0;
  bool have_prev_ = false;
  int64_t t0_ = 0;
  uint64_t spokes_ = 0, hits_ = 0;
  std::vector<uint8_t> mask_;
  std::vector<uint32_t> prefix_;
  std::vector<uint32_t> cand_;  // cells at or above the threshold floor, ascending
  std::vector<uint8_t> window_;
};

}  // namespace pelorus::radar_simrad
