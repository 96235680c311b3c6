// Spatial clutter density learnt on line (persistent-clutter suppression).
//
// Quays, moored boats and other fixed reflectors keep producing plots at the
// same places. A homogeneous clutter density makes each of them look like a
// (stationary) target, so false tracks get confirmed. The map keeps, per cell
// of the NED plane, an exponentially forgotten average of the number of
// unexplained plots per scan; the tracker uses max(lambda, map density) as the
// clutter density at a plot. Plots are weighted by how little confirmed
// tracks explain them, so a real target does not teach the map that it is
// clutter while it is tracked.
#pragma once

#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace pelorus::ipda {

class ClutterMap {
 public:
  ClutterMap(double cell_m, double time_constant_s);

  struct Hit {
    double north;
    double east;
    double weight;  // 0..1, share of the plot that counts as clutter
  };
  // Adds one scan's plots. `dt_s` is the time since the previous scan (used
  // for the per-scan forgetting factor).
  void add_scan(int64_t stamp_ns, double dt_s, const std::vector<Hit>& hits);

  // Clutter density (1/m^2 per scan) around (north, east) at `stamp_ns`:
  // the 3x3-cell average, corrected for the map's finite history.
  double density(double north, double east, int64_t stamp_ns) const;

  size_t cell_count() const { return cells_.size(); }

 private:
  struct Cell {
    double value = 0.0;  // expected unexplained plots per scan in the cell
    int64_t stamp_ns = 0;
  };
  int64_t key(int64_t i, int64_t j) const { return (i << 32) ^ (j & 0xffffffffLL); }
  double decayed(const Cell& c, int64_t stamp_ns) const;

  double cell_m_;
  double tau_s_;
  bool started_ = false;
  int64_t first_ns_ = 0;
  double first_dt_s_ = 0.0;
  // Looked up by key only; never iterated, so its order cannot leak into output.
  std::unordered_map<int64_t, Cell> cells_;
};

}  // namespace pelorus::ipda
