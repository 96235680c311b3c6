#include "pelorus/ipda/evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pelorus::ipda {

std::vector<int> hungarian(const std::vector<std::vector<double>>& cost) {
  const size_t rows = cost.size();
  if (rows == 0) return {};
  const size_t cols = cost[0].size();
  if (cols == 0) return std::vector<int>(rows, -1);
  // Shortest augmenting path with potentials (Kuhn-Munkres), on the
  // orientation with rows <= columns.
  const bool transpose = rows > cols;
  const size_t n = transpose ? cols : rows, m = transpose ? rows : cols;
  auto a = [&](size_t i, size_t j) { return transpose ? cost[j][i] : cost[i][j]; };
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(n + 1, 0.0), v(m + 1, 0.0);
  std::vector<size_t> p(m + 1, 0), way(m + 1, 0);
  for (size_t i = 1; i <= n; ++i) {
    p[0] = i;
    size_t j0 = 0;
    std::vector<double> minv(m + 1, inf);
    std::vector<char> used(m + 1, 0);
    do {
      used[j0] = 1;
      const size_t i0 = p[j0];
      double delta = inf;
      size_t j1 = 0;
      for (size_t j = 1; j <= m; ++j) {
        if (used[j]) continue;
        const double cur = a(i0 - 1, j - 1) - u[i0] - v[j];
        if (cur < minv[j]) {
          minv[j] = cur;
          way[j] = j0;
        }
        if (minv[j] < delta) {
          delta = minv[j];
          j1 = j;
        }
      }
      for (size_t j = 0; j <= m; ++j) {
        if (used[j]) {
          u[p[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (p[j0] != 0);
    do {
      const size_t j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0);
  }
  std::vector<int> result(rows, -1);
  for (size_t j = 1; j <= m; ++j) {
    if (p[j] == 0) continue;
    if (transpose) {
      result[j - 1] = static_cast<int>(p[j] - 1);
    } else {
      result[p[j] - 1] = static_cast<int>(j - 1);
    }
  }
  return result;
}

double gospa(const std::vector<TruthPoint>& truth, const std::vector<EstimatePoint>& est, double c,
             double p, double alpha) {
  const size_t n = truth.size(), m = est.size();
  const double cp = std::pow(c, p);
  if (n == 0 || m == 0) return std::pow(cp / alpha * static_cast<double>(n + m), 1.0 / p);
  std::vector<std::vector<double>> cost(n, std::vector<double>(m));
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = 0; j < m; ++j) {
      const double d = std::hypot(truth[i].north - est[j].north, truth[i].east - est[j].east);
      cost[i][j] = std::pow(std::min(d, c), p);
    }
  }
  const auto assign = hungarian(cost);
  double sum = 0.0;
  for (size_t i = 0; i < n; ++i) {
    if (assign[i] >= 0) sum += cost[i][static_cast<size_t>(assign[i])];
  }
  const double unassigned = static_cast<double>(n > m ? n - m : m - n);
  return std::pow(sum + cp / alpha * unassigned, 1.0 / p);
}

void Evaluator::add_scan(double time_s, const std::vector<TruthPoint>& truth,
                         const std::vector<EstimatePoint>& confirmed) {
  gospa_.push_back(gospa(truth, confirmed, p_.gospa_c, p_.gospa_p, p_.gospa_alpha));
  const double thr = p_.pair_distance_m;
  // Optimal pairing; a pair at or beyond the threshold costs as much as
  // leaving both unpaired, so the assignment never prefers it.
  std::vector<int> assign(truth.size(), -1);
  if (!truth.empty() && !confirmed.empty()) {
    std::vector<std::vector<double>> cost(truth.size(), std::vector<double>(confirmed.size()));
    for (size_t i = 0; i < truth.size(); ++i) {
      for (size_t j = 0; j < confirmed.size(); ++j) {
        const double d =
            std::hypot(truth[i].north - confirmed[j].north, truth[i].east - confirmed[j].east);
        cost[i][j] = std::min(d, thr) * std::min(d, thr);
      }
    }
    assign = hungarian(cost);
    for (size_t i = 0; i < truth.size(); ++i) {
      if (assign[i] >= 0 && cost[i][static_cast<size_t>(assign[i])] >= thr * thr) assign[i] = -1;
    }
  }
  for (const EstimatePoint& e : confirmed) {
    IdLife& life = ids_[e.id];
    ++life.life;
    for (const TruthPoint& t : truth) {
      if (std::hypot(t.north - e.north, t.east - e.east) < thr) {
        ++life.near;
        break;
      }
    }
  }
  for (size_t i = 0; i < truth.size(); ++i) {
    const TruthPoint& t = truth[i];
    auto [it, fresh] = targets_.try_emplace(t.id);
    TargetState& ts = it->second;
    if (fresh) {
      ts.s.id = t.id;
      ts.first_time_s = time_s;
    }
    ++ts.s.scans;
    ++target_scans_;
    if (assign[i] < 0) continue;
    const EstimatePoint& e = confirmed[static_cast<size_t>(assign[i])];
    ++ts.s.paired;
    ++paired_scans_;
    if (ts.s.time_to_confirm_s < 0.0) ts.s.time_to_confirm_s = time_s - ts.first_time_s;
    if (ts.has_last && ts.last_id != e.id) ++ts.s.breaks;
    ts.last_id = e.id;
    ts.has_last = true;
    if (std::find(ts.s.track_ids.begin(), ts.s.track_ids.end(), e.id) == ts.s.track_ids.end()) {
      ts.s.track_ids.push_back(e.id);
    }
    const double dn = t.north - e.north, de = t.east - e.east;
    sq_pos_ += dn * dn + de * de;
    ++n_pos_;
    if (t.has_velocity) {
      const double dvn = t.v_north - e.v_north, dve = t.v_east - e.v_east;
      sq_vel_ += dvn * dvn + dve * dve;
      ++n_vel_;
    }
  }
}

EvalResult Evaluator::finish() const {
  EvalResult r;
  r.scans = gospa_.size();
  r.gospa = gospa_;
  double g = 0.0, g2 = 0.0;
  for (double v : gospa_) {
    g += v;
    g2 += v * v;
  }
  r.gospa_mean = gospa_.empty() ? 0.0 : g / static_cast<double>(gospa_.size());
  r.gospa_rms = gospa_.empty() ? 0.0 : std::sqrt(g2 / static_cast<double>(gospa_.size()));
  r.confirmed_tracks = ids_.size();
  for (const auto& [id, life] : ids_) {
    if (2 * life.near < life.life) ++r.false_tracks;
  }
  r.true_targets = targets_.size();
  double ttc = 0.0, per_target = 0.0;
  size_t n_ttc = 0;
  for (const auto& [id, ts] : targets_) {
    r.targets.push_back(ts.s);
    r.track_breaks += ts.s.breaks;
    per_target += static_cast<double>(ts.s.track_ids.size());
    if (ts.s.time_to_confirm_s >= 0.0) {
      ttc += ts.s.time_to_confirm_s;
      ++n_ttc;
    } else {
      ++r.targets_never_tracked;
    }
  }
  r.tracks_per_target = targets_.empty() ? 0.0 : per_target / static_cast<double>(targets_.size());
  r.time_to_confirm_s = n_ttc ? ttc / static_cast<double>(n_ttc) : -1.0;
  r.rms_position_m = n_pos_ ? std::sqrt(sq_pos_ / static_cast<double>(n_pos_)) : 0.0;
  r.rms_velocity_mps = n_vel_ ? std::sqrt(sq_vel_ / static_cast<double>(n_vel_)) : 0.0;
  r.coverage =
      target_scans_ ? static_cast<double>(paired_scans_) / static_cast<double>(target_scans_) : 0.0;
  return r;
}

nlohmann::ordered_json eval_result_value(const EvalResult& r, double ms_per_scan) {
  nlohmann::ordered_json o;
  o["gospa_mean"] = r.gospa_mean;
  o["gospa_rms"] = r.gospa_rms;
  o["track_breaks"] = r.track_breaks;
  o["false_tracks"] = r.false_tracks;
  o["confirmed_tracks"] = r.confirmed_tracks;
  o["true_targets"] = r.true_targets;
  o["tracks_per_target"] = r.tracks_per_target;
  o["time_to_confirm_s"] = r.time_to_confirm_s;
  o["targets_never_tracked"] = r.targets_never_tracked;
  o["rms_position_m"] = r.rms_position_m;
  o["rms_velocity_mps"] = r.rms_velocity_mps;
  o["coverage"] = r.coverage;
  o["scans"] = r.scans;
  o["ms_per_scan"] = ms_per_scan;
  o["targets"] = nlohmann::ordered_json::array();
  for (const auto& t : r.targets) {
    o["targets"].push_back({{"id", t.id},
                            {"scans", t.scans},
                            {"paired", t.paired},
                            {"breaks", t.breaks},
                            {"time_to_confirm_s", t.time_to_confirm_s},
                            {"track_ids", t.track_ids}});
  }
  return o;
}

std::string eval_result_json(const EvalResult& r, double ms_per_scan) {
  return eval_result_value(r, ms_per_scan).dump();
}

}  // namespace pelorus::ipda
