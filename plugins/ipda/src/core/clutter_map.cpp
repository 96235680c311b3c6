#include "pelorus/ipda/clutter_map.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace pelorus::ipda {

ClutterMap::ClutterMap(double cell_m, double time_constant_s)
    : cell_m_(cell_m), tau_s_(time_constant_s) {}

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
    const auto i = static_cast<int64_t>(std::floor(h.north / cell_m_));
    const auto j = static_cast<int64_t>(std::floor(h.east / cell_m_));
    counts[key(i, j)] += h.weight;
  }
  for (const auto& [k, n] : counts) {
    Cell& c = cells_[k];
    c.value = decayed(c, stamp_ns) + gain * n;
    c.stamp_ns = stamp_ns;
  }
}

double ClutterMap::density(double north, double east, int64_t stamp_ns) const {
  if (!started_) return 0.0;
  const auto i0 = static_cast<int64_t>(std::floor(north / cell_m_));
  const auto j0 = static_cast<int64_t>(std::floor(east / cell_m_));
  double sum = 0.0;
  for (int64_t di = -1; di <= 1; ++di) {
    for (int64_t dj = -1; dj <= 1; ++dj) {
      auto it = cells_.find(key(i0 + di, j0 + dj));
      if (it != cells_.end()) sum += decayed(it->second, stamp_ns);
    }
  }
  // An average that started at zero underestimates by 1 - exp(-history/tau).
  const double history_s = static_cast<double>(stamp_ns - first_ns_) * 1e-9 + first_dt_s_;
  const double norm = -std::expm1(-std::max(history_s, 1e-3) / tau_s_);
  return sum / norm / (9.0 * cell_m_ * cell_m_);
}

}  // namespace pelorus::ipda
