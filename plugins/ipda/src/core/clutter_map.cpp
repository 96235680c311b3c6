#include "pelorus/ipda/clutter_map.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

namespace pelorus::ipda {

ClutterMap::ClutterMap(double cell_m, double time_constant_s)
    : geometry_(Geometry::kNed), cell_m_(cell_m), tau_s_(time_constant_s) {}

ClutterMap::ClutterMap(double range_cell_m, double bearing_cell_rad, double time_constant_s)
    : geometry_(Geometry::kPolar), cell_m_(range_cell_m), tau_s_(time_constant_s) {
  const double two_pi = 2.0 * std::numbers::pi;
  bearing_cells_ = std::max<int64_t>(4, std::llround(two_pi / bearing_cell_rad));
  bearing_rad_ = two_pi / static_cast<double>(bearing_cells_);
}

ClutterMap::Index ClutterMap::index(double north, double east, double sensor_north,
                                    double sensor_east) const {
  if (geometry_ == Geometry::kNed) {
    return {static_cast<int64_t>(std::floor(north / cell_m_)),
            static_cast<int64_t>(std::floor(east / cell_m_))};
  }
  const double dn = north - sensor_north, de = east - sensor_east;
  double b = std::atan2(de, dn);
  if (b < 0.0) b += 2.0 * std::numbers::pi;
  const auto j =
      std::min<int64_t>(static_cast<int64_t>(std::floor(b / bearing_rad_)), bearing_cells_ - 1);
  return {static_cast<int64_t>(std::floor(std::hypot(dn, de) / cell_m_)), j};
}

double ClutterMap::area(int64_t i) const {
  if (geometry_ == Geometry::kNed) return cell_m_ * cell_m_;
  // Annulus sector between i dr and (i + 1) dr.
  return bearing_rad_ * cell_m_ * cell_m_ * (static_cast<double>(i) + 0.5);
}

void ClutterMap::set_prior_density(double density) {
  prior_ = density;
}

double ClutterMap::decayed(const Cell& c, int64_t stamp_ns) const {
  const double age_s = static_cast<double>(stamp_ns - c.stamp_ns) * 1e-9;
  return age_s <= 0.0 ? c.value : c.value * std::exp(-age_s / tau_s_);
}

void ClutterMap::add_scan(int64_t stamp_ns, double dt_s, const std::vector<Hit>& hits) {
  if (!started_) {
    started_ = true;
    first_ns_ = stamp_ns;
    first_dt_s_ = dt_s;
  }
  // Per-scan exponential average: v <- a v + (1 - a) count, a = exp(-dt/tau).
  const double gain = -std::expm1(-dt_s / tau_s_);
  // Accumulate per cell first (ordered map: deterministic, and cells get one
  // decay step per scan however many plots they hold).
  std::map<int64_t, double> counts;
  for (const Hit& h : hits) {
    if (h.weight <= 0.0) continue;
    const Index ix = index(h.north, h.east, h.sensor_north, h.sensor_east);
    counts[key(ix.i, ix.j)] += h.weight;
  }
  for (const auto& [k, n] : counts) {
    Cell& c = cells_[k];
    c.value = decayed(c, stamp_ns) + gain * n;
    c.stamp_ns = stamp_ns;
  }
}

double ClutterMap::density(double north, double east, int64_t stamp_ns, double sensor_north,
                           double sensor_east) const {
  if (!started_) return 0.0;
  const Index c = index(north, east, sensor_north, sensor_east);
  double sum = 0.0, a = 0.0;
  for (int64_t di = -1; di <= 1; ++di) {
    const int64_t i = c.i + di;
    if (i < 0 && geometry_ == Geometry::kPolar) continue;  // no cell inside the antenna
    for (int64_t dj = -1; dj <= 1; ++dj) {
      int64_t j = c.j + dj;
      if (geometry_ == Geometry::kPolar) j = (j + bearing_cells_) % bearing_cells_;
      a += area(i);
      auto it = cells_.find(key(i, j));
      if (it != cells_.end()) sum += decayed(it->second, stamp_ns);
    }
  }
  const double history_s = static_cast<double>(stamp_ns - first_ns_) * 1e-9 + first_dt_s_;
  if (prior_ > 0.0) {
    // The map started empty: the share exp(-history/tau) of its memory that
    // the data has not filled yet is filled with the prior density.
    return sum / a + prior_ * std::exp(-std::max(history_s, 0.0) / tau_s_);
  }
  // No prior: an average that started at zero underestimates by
  // 1 - exp(-history/tau); divide it out (a fresh map learns at full weight).
  const double norm = -std::expm1(-std::max(history_s, 1e-3) / tau_s_);
  return sum / norm / a;
}

}  // namespace pelorus::ipda
