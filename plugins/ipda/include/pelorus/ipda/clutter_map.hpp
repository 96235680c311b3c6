// Spatial clutter density learnt on line (clutter that the tracker should not
// turn into tracks, and a clutter density that follows the sensor instead of
// a tuned constant).
//
// Two cell geometries:
// - NED: square cells fixed in the graph frame. Quays, moored boats and other
//   fixed reflectors keep producing plots at the same places; a homogeneous
//   clutter density makes each of them look like a (stationary) target.
// - Polar: range x bearing cells around the antenna of each plot (bearing from
//   north). Sea clutter depends on the range from the radar and on the wind
//   direction, and moves with the own ship, so it is learnt in the radar's
//   own coordinates. A cell's area grows with range (r dr dtheta), so the
//   same plot count far out is a much lower density than close in.
//
// Adaptation: per cell, an exponentially forgotten average (time constant
// tau) of the number of unexplained plots per scan, each plot weighted by how
// little the tracks explain it (so a tracked boat does not teach the map that
// it is clutter; a preliminary track explains its plots by its existence
// probability). The density is read as the 3x3-cell average (count / area),
// completed for the share exp(-history / tau) of a full memory the map has not
// had time to fill in one of two ways:
// - without a prior (the NED map of the tracker): divided by 1 - exp(-h/tau),
//   so a fresh map learns at full weight at once -- a quay present from the
//   start is clutter after a scan or two, before its track can confirm;
// - with a prior density (the polar map; the tracker gives clutter_density):
//   plus prior * exp(-h/tau), so the map starts at the prior and moves to the
//   data over tau -- diffuse sea clutter is learnt without a target's first
//   plots in an empty map reading as dense clutter and slowing its
//   confirmation (200 simulated targets: 190 vs 181 confirmed by scan 8).
#pragma once

#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace pelorus::ipda {

class ClutterMap {
 public:
  enum class Geometry { kNed, kPolar };
  // NED map: square cells of `cell_m`.
  ClutterMap(double cell_m, double time_constant_s);
  // Polar map: `range_cell_m` x `bearing_cell_rad` cells (the bearing cell is
  // rounded so that a whole number of cells, at least four, fills the circle).
  ClutterMap(double range_cell_m, double bearing_cell_rad, double time_constant_s);

  struct Hit {
    double north;
    double east;
    double weight;              // 0..1, share of the plot that counts as clutter
    double sensor_north = 0.0;  // antenna position (polar geometry only), m
    double sensor_east = 0.0;
  };
  // Adds one scan's plots. `dt_s` is the time since the previous scan (used
  // for the per-scan forgetting factor).
  void add_scan(int64_t stamp_ns, double dt_s, const std::vector<Hit>& hits);

  // Clutter density (1/m^2 per scan) around (north, east) at `stamp_ns`:
  // the 3x3-cell average, corrected for the map's finite history. The sensor
  // position is used by the polar geometry only.
  double density(double north, double east, int64_t stamp_ns, double sensor_north = 0.0,
                 double sensor_east = 0.0) const;

  // Density assumed before any data (1/m^2 per scan); 0 (none) by default.
  void set_prior_density(double density);

  size_t cell_count() const { return cells_.size(); }
  Geometry geometry() const { return geometry_; }

 private:
  struct Cell {
    double value = 0.0;  // expected unexplained plots per scan in the cell
    int64_t stamp_ns = 0;
  };
  struct Index {
    int64_t i, j;
  };
  Index index(double north, double east, double sensor_north, double sensor_east) const;
  double area(int64_t i) const;
  int64_t key(int64_t i, int64_t j) const { return (i << 32) ^ (j & 0xffffffffLL); }
  double decayed(const Cell& c, int64_t stamp_ns) const;

  Geometry geometry_;
  double cell_m_;  // NED cell side, or polar range cell
  double bearing_rad_ = 0.0;
  int64_t bearing_cells_ = 0;
  double tau_s_;
  double prior_ = 0.0;
  bool started_ = false;
  int64_t first_ns_ = 0;
  double first_dt_s_ = 0.0;
  // Looked up by key only; never iterated, so its order cannot leak into output.
  std::unordered_map<int64_t, Cell> cells_;
};

}  // namespace pelorus::ipda
