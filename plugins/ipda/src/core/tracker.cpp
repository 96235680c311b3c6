#include "pelorus/ipda/tracker.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <unordered_map>

#include "pelorus/tracking/imm.hpp"

namespace pelorus::ipda {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

std::string fmt_plot(size_t i, const char* why) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "plot %zu rejected: %s", i, why);
  return buf;
}

bool finite(double v) {
  return std::isfinite(v);
}

// Why a plot is unusable, or nullptr if it is fine.
const char* plot_problem(const Plot& p, bool need_sigmas) {
  if (!finite(p.north) || !finite(p.east)) return "position is NaN or infinite";
  if (!finite(p.sensor_north) || !finite(p.sensor_east))
    return "sensor position is NaN or infinite";
  if (std::abs(p.north) > 1e8 || std::abs(p.east) > 1e8) return "position beyond 1e8 m";
  for (double c : p.cov_ne) {
    if (!finite(c)) return "covariance is NaN or infinite";
  }
  const double nn = p.cov_ne[0], ne = p.cov_ne[1], en = p.cov_ne[2], ee = p.cov_ne[3];
  if (std::abs(ne - en) > 1e-6 * (std::abs(nn) + std::abs(ee)) + 1e-12) {
    return "covariance is not symmetric";
  }
  if (nn <= 0.0 || ee <= 0.0 || nn * ee - ne * en <= 0.0)
    return "covariance is not positive definite";
  if (need_sigmas) {
    if (!finite(p.sigma_range) || p.sigma_range <= 0.0) return "sigma_range is not positive";
    if (!finite(p.sigma_bearing) || p.sigma_bearing <= 0.0) return "sigma_bearing is not positive";
  }
  return nullptr;
}

// Uniform grid over the plots of one scan, so each gate only looks at the
// plots in the cells its bounding box touches: O(plots) to build, and per
// track O(plots near it) to query.
class PlotGrid {
 public:
  PlotGrid(const std::vector<Plot>& plots, const std::vector<uint32_t>& valid, double cell)
      : plots_(plots), cell_(cell) {
    cells_.reserve(valid.size());
    for (uint32_t i : valid)
      cells_[key(cell_index(plots[i].north), cell_index(plots[i].east))].push_back(i);
    valid_ = &valid;
  }
  // Calls f(plot index) for every plot in the box, in ascending index order
  // within a cell and cell by cell in a fixed order.
  template <class F>
  void query(double n0, double n1, double e0, double e1, F&& f) const {
    const int64_t i0 = cell_index(n0), i1 = cell_index(n1);
    const int64_t j0 = cell_index(e0), j1 = cell_index(e1);
    const double ncells = static_cast<double>(i1 - i0 + 1) * static_cast<double>(j1 - j0 + 1);
    if (ncells > static_cast<double>(cells_.size())) {
      // A huge gate: scanning the plots is cheaper than visiting empty cells.
      for (uint32_t i : *valid_) {
        const Plot& p = plots_[i];
        if (p.north >= n0 && p.north <= n1 && p.east >= e0 && p.east <= e1) f(i);
      }
      return;
    }
    for (int64_t i = i0; i <= i1; ++i) {
      for (int64_t j = j0; j <= j1; ++j) {
        auto it = cells_.find(key(i, j));
        if (it == cells_.end()) continue;
        for (uint32_t k : it->second) f(k);
      }
    }
  }

 private:
  int64_t cell_index(double v) const { return static_cast<int64_t>(std::floor(v / cell_)); }
  static int64_t key(int64_t i, int64_t j) { return (i << 32) ^ (j & 0xffffffffLL); }
  const std::vector<Plot>& plots_;
  const std::vector<uint32_t>* valid_;
  double cell_;
  // Only looked up, never iterated: hash order cannot reach the output.
  std::unordered_map<int64_t, std::vector<uint32_t>> cells_;
};

}  // namespace

Tracker::Tracker(const TrackerParams& params) : params_(params) {
  const std::string err = validate_tracker_params(params_);
  if (!err.empty()) throw std::invalid_argument(err);
  sigma_bearing_rad_ = params_.sigma_bearing_deg * kDegToRad;
  gamma_ = gate_threshold_2dof(params_.gate_probability);
  gamma_excl_ = params_.init_exclusion_probability > 0.0
                    ? gate_threshold_2dof(params_.init_exclusion_probability)
                    : 0.0;
  H_ = position_matrix();
  imm_ = params_.motion_model == "imm";
  // The prior enters as prior_scans pseudo track-scans at the configured P_D,
  // forgotten like the data, so it steers the start and not the long run.
  pd_visible_ = params_.detection_probability_prior_scans;
  pd_detected_ = pd_visible_ * params_.detection_probability * params_.gate_probability;
  if (params_.clutter_map) {
    if (params_.clutter_map_geometry == "polar") {
      map_ = std::make_unique<ClutterMap>(params_.clutter_map_range_cell_m,
                                          params_.clutter_map_bearing_cell_deg * kDegToRad,
                                          params_.clutter_map_time_constant_s);
    } else {
      map_ = std::make_unique<ClutterMap>(params_.clutter_map_cell_m,
                                          params_.clutter_map_time_constant_s);
    }
    if (params_.clutter_map_geometry == "polar") {
      map_->set_prior_density(params_.clutter_map_prior_density > 0.0
                                  ? params_.clutter_map_prior_density
                                  : params_.clutter_density);
    }
  }
}

int Tracker::lost_gate(const Vec2& z, const Mat2& R) const {
  int best = -1;
  double best_d2 = gamma_;
  for (size_t k = 0; k < lost_.size(); ++k) {
    const Track& l = lost_[k].track;
    const Vec2 d = z - H_ * l.x;
    const Mat2 S = H_ * l.P * H_.transpose() + R;
    const double d2 = d.dot(S.inverse() * d);
    if (d2 <= best_d2) {
      best_d2 = d2;
      best = static_cast<int>(k);
    }
  }
  return best;
}

double Tracker::detection_probability() const {
  if (!params_.detection_probability_online) return params_.detection_probability;
  // Below a thousandth of a track-scan of evidence the ratio is noise: keep the prior.
  if (pd_visible_ < 1e-3) return params_.detection_probability;
  return std::clamp(pd_detected_ / pd_visible_ / params_.gate_probability, 0.05, 0.99);
}

Mat2 Tracker::measurement_cov(const Vec2& at, const Plot& plot) const {
  const double sr = params_.use_plot_sigmas ? plot.sigma_range : params_.sigma_range_m;
  const double sb = params_.use_plot_sigmas ? plot.sigma_bearing : sigma_bearing_rad_;
  return polar_cov(at, plot, sr, sb);
}

Mat2 Tracker::polar_cov(const Vec2& at, const Plot& plot, double sr, double sb) const {
  // Jacobian at the predicted position, not at the plot, so that the weight of
  // a plot does not depend on its own noise (less correlation bias).
  Mat2 R = polar_to_ned_covariance_at(at(0) - plot.sensor_north, at(1) - plot.sensor_east, sr, sb);
  R += Mat2::Identity() * params_.sigma_cartesian_m * params_.sigma_cartesian_m;
  return R;
}

double Tracker::clutter_at(const Plot& plot, int64_t stamp_ns) const {
  double lambda = params_.clutter_density;
  if (map_) {
    lambda = std::max(lambda, map_->density(plot.north, plot.east, stamp_ns, plot.sensor_north,
                                            plot.sensor_east));
  }
  return lambda;
}

void Tracker::imm_predict(Track& t, double dt) const {
  const double s =
      tracking::imm_switch_over(params_.imm_switch_probability, dt, params_.markov_interval_s);
  std::array<double, kModes> c{};
  std::array<Vec4, kModes> x0;
  std::array<Mat4, kModes> P0;
  tracking::imm_mix<kModes>(t.mu, tracking::imm_transition_2(s), t.xm, t.Pm, &c, &x0, &P0);
  const Mat4 F = ncv_transition(dt);
  const double q[kModes] = {params_.process_noise, params_.imm_process_noise_high};
  for (int m = 0; m < kModes; ++m) {
    t.xm[m] = F * x0[m];
    t.Pm[m] = F * P0[m] * F.transpose() + ncv_process_noise(dt, q[m]);
  }
  t.mu = c;
  tracking::moment_match<kModes>(t.mu, t.xm, t.Pm, &t.x, &t.P);
}

void Tracker::imm_update(Track& t, const std::vector<Gated>& gated, double b0,
                         const std::vector<double>& b) const {
  // Joint posterior of (mode m, association k): the association marginals b times
  // P(m | k) = mu_m l_{m,k} / sum_m' mu_m' l_{m',k} (P(m | no plot) = mu_m). This is the
  // IMM-PDA for the parallel IPDA and, since a joint event's likelihood factorises per track,
  // also exact for JIPDA's marginals.
  std::array<double, kModes> mu_post{};
  for (int m = 0; m < kModes; ++m) {
    const Vec4 xp = t.xm[m];
    const Mat4 Pp = t.Pm[m];
    const double w0 = b0 * t.mu[m];
    double wsum = w0;
    Vec4 xacc = w0 * xp;
    Mat4 Pacc = w0 * Pp;
    // Components: the prediction (no plot) and each plot's Kalman update in this mode.
    thread_local std::vector<std::pair<double, Vec4>> comps;
    comps.clear();
    comps.emplace_back(w0, xp);
    for (size_t k = 0; k < gated.size(); ++k) {
      const Gated& g = gated[k];
      const double w = g.ratio > 0.0 ? b[k] * t.mu[m] * g.mode_ratio[m] / g.ratio : 0.0;
      if (!(w > 0.0)) continue;
      const Mat42 W = Pp * H_.transpose() * g.mode_S_inv[m];
      const Vec4 xi = xp + W * g.mode_nu[m];
      comps.emplace_back(w, xi);
      wsum += w;
      xacc += w * xi;
      Pacc += w * (Pp - W * H_ * Pp);
    }
    mu_post[m] = wsum;
    if (!(wsum > 1e-300)) continue;  // mode ruled out: keep its prediction
    const Vec4 xm = xacc / wsum;
    for (const auto& [w, xi] : comps) Pacc += w * (xi - xm) * (xi - xm).transpose();
    t.xm[m] = xm;
    const Mat4 Pm = Pacc / wsum;
    t.Pm[m] = 0.5 * (Pm + Pm.transpose());
  }
  double total = 0.0;
  for (double v : mu_post) total += v;
  if (total > 0.0) {
    for (int m = 0; m < kModes; ++m) t.mu[m] = mu_post[m] / total;
  }
  tracking::moment_match<kModes>(t.mu, t.xm, t.Pm, &t.x, &t.P);
}

void Tracker::predict(Track& t, double dt) const {
  if (dt > 0.0 && imm_) {
    imm_predict(t, dt);
  } else if (dt > 0.0) {
    const Mat4 F = ncv_transition(dt);
    t.x = F * t.x;
    t.P = F * t.P * F.transpose() + ncv_process_noise(dt, params_.process_noise);
  }
  // Existence (and visibility) Markov chain over the elapsed time.
  const double k = dt / params_.markov_interval_s;
  const double ps = std::pow(params_.survival_probability, k);
  if (params_.visibility_model) {
    const double loss = 1.0 - std::pow(1.0 - params_.visibility_loss_probability, k);
    const double rec = 1.0 - std::pow(1.0 - params_.visibility_recovery_probability, k);
    const double pv = t.p_visible, pi = t.p_invisible;
    t.p_visible = ps * (pv * (1.0 - loss) + pi * rec);
    t.p_invisible = ps * (pv * loss + pi * (1.0 - rec));
  } else {
    t.p_visible *= ps;
    t.p_invisible = 0.0;
  }
}

TrackEstimate Tracker::estimate(const Track& t, TrackStatus status) const {
  TrackEstimate e;
  e.id = t.id;
  e.status = status;
  e.x = t.x;
  e.P = t.P;
  e.existence = t.existence();
  e.visibility = e.existence > 0.0 ? t.p_visible / e.existence : 0.0;
  e.first_stamp_ns = t.first_ns;
  e.last_update_ns = t.last_update_ns;
  e.manoeuvre_probability = imm_ ? t.mu[1] : 0.0;
  return e;
}

void Tracker::associate(std::vector<std::vector<Gated>>& gated, const ScanContext& ctx) {
  for (size_t i = 0; i < tracks_.size(); ++i) ipda_update(tracks_[i], gated[i], ctx);
}

void Tracker::ipda_update(Track& t, const std::vector<Gated>& gated, const ScanContext& ctx) {
  const double pd = ctx.pd, pg = ctx.pg;
  double sum_ratio = 0.0;
  for (const Gated& g : gated) sum_ratio += g.ratio;
  // Existence update: visible branch times the likelihood ratio
  // L = 1 - P_D P_G + sum P_D l_i / lambda_i; invisible and non-existing
  // branches unchanged (Markov chain two; chain one has p_invisible = 0).
  const double L = 1.0 - pd * pg + sum_ratio;
  const double pv = t.p_visible, pi = t.p_invisible;
  const double Z = pv * L + pi + (1.0 - pv - pi);
  // PDA weights conditional on existence.
  const double w0 = pv * (1.0 - pd * pg) + pi;
  const double wsum = w0 + pv * sum_ratio;
  // Posterior expected detections (EM statistic of P_D P_G): P(exists, detected) = pv sum_ratio /
  // Z.
  const bool update_state = !gated.empty() && wsum > 0.0;
  std::vector<double>& b = weights_scratch_;
  b.clear();
  if (update_state) {
    for (const Gated& g : gated) b.push_back(pv * g.ratio / wsum);
  }
  apply_posterior(t, gated, pv * L / Z, pi / Z, pv * sum_ratio / Z, update_state,
                  update_state ? w0 / wsum : 1.0, b, ctx);
}

void Tracker::apply_posterior(Track& t, const std::vector<Gated>& gated, double p_visible,
                              double p_invisible, double p_detected, bool update_state, double b0,
                              const std::vector<double>& b, const ScanContext& ctx) {
  t.p_visible = p_visible;
  t.p_invisible = p_invisible;
  if (t.confirmed) {
    // Posterior expected detections and visible opportunities (EM statistic
    // of P_D P_G): P(exists, detected) and P(exists, visible).
    pd_detected_ += p_detected;
    pd_visible_ += t.p_visible;
  }
  if (!update_state) return;
  if (imm_) {
    double beta_meas = 0.0;
    for (size_t k = 0; k < gated.size(); ++k) {
      beta_meas += b[k];
      (*ctx.explained)[gated[k].plot] += t.confirmed ? b[k] : b[k] * (t.p_visible + t.p_invisible);
    }
    imm_update(t, gated, b0, b);
    if (beta_meas >= 0.5) t.last_update_ns = ctx.now;
    return;
  }
  const Mat4 P = t.P;
  const Vec4 x = t.x;
  Vec4 xm = b0 * x;
  Mat4 Pm = b0 * P;
  std::vector<Vec4> xs;
  xs.reserve(gated.size());
  double beta_meas = 0.0;
  for (size_t k = 0; k < gated.size(); ++k) {
    const Gated& g = gated[k];
    const Mat42 W = P * H_.transpose() * g.S_inv;
    const Vec4 xi = x + W * g.nu;
    xs.push_back(xi);
    xm += b[k] * xi;
    Pm += b[k] * (P - W * H_ * P);
    beta_meas += b[k];
    // A preliminary track explains a plot by as much as it is believed to
    // exist: a young target track keeps its plots out of the clutter map,
    // a clutter-born one (low existence) does not.
    (*ctx.explained)[g.plot] += t.confirmed ? b[k] : b[k] * (t.p_visible + t.p_invisible);
  }
  // Spread of the means.
  Pm += b0 * (x - xm) * (x - xm).transpose();
  for (size_t k = 0; k < gated.size(); ++k) Pm += b[k] * (xs[k] - xm) * (xs[k] - xm).transpose();
  t.x = xm;
  t.P = 0.5 * (Pm + Pm.transpose());
  if (beta_meas >= 0.5) t.last_update_ns = ctx.now;
}

ScanResult Tracker::process(const Scan& scan) {
  ScanResult out;
  if (have_time_ && scan.stamp_ns <= last_ns_) {
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "scan rejected: time %lld ns does not advance past the previous scan %lld ns",
                  static_cast<long long>(scan.stamp_ns), static_cast<long long>(last_ns_));
    out.accepted = false;
    out.rejections.emplace_back(buf);
    for (const Track& t : tracks_) {
      (t.confirmed ? out.confirmed : out.preliminary)
          .push_back(
              estimate(t, t.confirmed ? TrackStatus::kConfirmed : TrackStatus::kPreliminary));
    }
    return out;
  }
  const double dt = have_time_ ? static_cast<double>(scan.stamp_ns - last_ns_) * 1e-9 : 0.0;
  have_time_ = true;
  last_ns_ = scan.stamp_ns;
  const int64_t now = scan.stamp_ns;
  const auto& plots = scan.plots;

  // 1. Validate plots.
  std::vector<uint32_t> valid;
  valid.reserve(plots.size());
  for (size_t i = 0; i < plots.size(); ++i) {
    if (const char* why = plot_problem(plots[i], params_.use_plot_sigmas)) {
      out.rejections.push_back(fmt_plot(i, why));
    } else {
      valid.push_back(static_cast<uint32_t>(i));
    }
  }
  out.plots_used = valid.size();

  // Clutter density at each plot, computed once (the map is read before this
  // scan is added to it).
  std::vector<double> lambda(plots.size(), params_.clutter_density);
  for (uint32_t i : valid) lambda[i] = clutter_at(plots[i], now);

  // 2. Predict.
  for (Track& t : tracks_) predict(t, dt);
  if (!lost_.empty()) {
    const double window_ns = params_.reinit_window_s * 1e9;
    std::erase_if(
        lost_, [&](const Lost& l) { return static_cast<double>(now - l.deleted_ns) > window_ns; });
    if (dt > 0.0) {
      const Mat4 F = ncv_transition(dt);
      // With the IMM a lost track may be turning: predict it with the wider mode.
      const double q = imm_ ? std::max(params_.process_noise, params_.imm_process_noise_high)
                            : params_.process_noise;
      const Mat4 Q = ncv_process_noise(dt, q);
      for (Lost& l : lost_) {
        l.track.x = F * l.track.x;
        l.track.P = F * l.track.P * F.transpose() + Q;
      }
    }
  }

  // 3. Gate and update every track independently (parallel IPDAs).
  double max_sr = params_.sigma_range_m, max_sb = sigma_bearing_rad_;
  if (params_.use_plot_sigmas) {
    max_sr = max_sb = 0.0;
    for (uint32_t i : valid) {
      max_sr = std::max(max_sr, plots[i].sigma_range);
      max_sb = std::max(max_sb, plots[i].sigma_bearing);
    }
  }
  PlotGrid grid(plots, valid, params_.grid_cell_m);
  std::vector<uint8_t> in_gate(plots.size(), 0);
  std::vector<double> explained(plots.size(), 0.0);  // sum of beta, see the clutter map
  const double pd = detection_probability();
  out.detection_probability = pd;
  const double pg = params_.gate_probability;
  if (params_.detection_probability_online && dt > 0.0) {
    const double keep = std::exp(-dt / params_.detection_probability_time_constant_s);
    pd_detected_ *= keep;
    pd_visible_ *= keep;
  }
  // Clutter window (non-parametric model): plots within rho of the prediction count as clutter
  // evidence even outside the gate.
  const bool window =
      params_.clutter_model == "nonparametric" && params_.clutter_window_area_m2 > 0.0;
  const double rho2 = window ? params_.clutter_window_area_m2 / std::numbers::pi : 0.0;
  std::vector<std::vector<Gated>> gated_all(tracks_.size());
  for (size_t ti = 0; ti < tracks_.size(); ++ti) {
    Track& t = tracks_[ti];
    std::vector<Gated>& gated = gated_all[ti];
    size_t in_window = 0;  // plots in the window but not in the gate
    const Vec2 zhat = H_ * t.x;
    const Mat2 HPH = H_ * t.P * H_.transpose();
    if (!valid.empty()) {
      // Bounding box of the gate with the largest noise any plot may bring.
      const Plot& ref = plots[valid.front()];
      const Mat2 Sbox = HPH + polar_cov(zhat, ref, max_sr, max_sb);
      const double gbox = t.confirmed ? std::max(gamma_, gamma_excl_) : gamma_;
      const double rho = std::sqrt(rho2) + 1.0;
      const double hn = std::max(1.1 * std::sqrt(gbox * Sbox(0, 0)) + 1.0, rho);
      const double he = std::max(1.1 * std::sqrt(gbox * Sbox(1, 1)) + 1.0, rho);
      grid.query(zhat(0) - hn, zhat(0) + hn, zhat(1) - he, zhat(1) + he, [&](uint32_t i) {
        const Plot& p = plots[i];
        const Mat2 S = HPH + measurement_cov(zhat, p);
        const Vec2 nu(p.north - zhat(0), p.east - zhat(1));
        const Mat2 S_inv = S.inverse();
        const double d2 = nu.dot(S_inv * nu);
        if (t.confirmed && d2 <= gamma_excl_) in_gate[i] = 1;  // no birth here
        if (!(d2 <= gamma_)) {
          if (window && nu.squaredNorm() <= rho2) ++in_window;
          return;
        }
        const double l =
            std::exp(-0.5 * d2) / (2.0 * std::numbers::pi * std::sqrt(S.determinant()));
        if (!imm_) {
          gated.push_back({i, pd * l, nu, S_inv});
          return;
        }
        // IMM: gate on the mixture's moment-matched prediction, weigh with the mode-mixed
        // likelihood sum_m mu_m l_m.
        Gated g{i, 0.0, nu, S_inv};
        for (int m = 0; m < kModes; ++m) {
          const Mat2 Sm = H_ * t.Pm[m] * H_.transpose() + measurement_cov(zhat, p);
          const Vec2 num(p.north - t.xm[m](0), p.east - t.xm[m](2));
          g.mode_S_inv[m] = Sm.inverse();
          g.mode_nu[m] = num;
          g.mode_ratio[m] = pd * std::exp(-0.5 * num.dot(g.mode_S_inv[m] * num)) /
                            (2.0 * std::numbers::pi * std::sqrt(Sm.determinant()));
          g.ratio += t.mu[m] * g.mode_ratio[m];
        }
        gated.push_back(g);
      });
      std::sort(gated.begin(), gated.end(),
                [](const Gated& a, const Gated& b) { return a.plot < b.plot; });
    }
    // Clutter density per gated plot: parametric/map value, or Musicki's
    // non-parametric m_k / V_k estimate (the same for all plots of the gate).
    if (params_.clutter_model == "nonparametric" && !gated.empty()) {
      const Mat2 S0 = HPH + measurement_cov(zhat, plots[gated.front().plot]);
      double V = std::numbers::pi * gamma_ * std::sqrt(S0.determinant());
      double m = static_cast<double>(gated.size());
      if (window && V < params_.clutter_window_area_m2) {
        // The window is the larger region: its plots over its area (the gate's plots outside
        // the disc are counted too; they are few, the gate being the smaller region).
        m += static_cast<double>(in_window);
        V = params_.clutter_window_area_m2;
      }
      const double lam = std::max((m - pd * pg * t.p_visible) / V, 1e-12);
      for (Gated& g : gated) {
        g.ratio /= lam;
        for (double& r : g.mode_ratio) r /= lam;
      }
    } else {
      for (Gated& g : gated) {
        g.ratio /= lambda[g.plot];
        for (double& r : g.mode_ratio) r /= lambda[g.plot];
      }
    }
    for (const Gated& g : gated) in_gate[g.plot] = 1;
  }
  // Gating reads only each track's own prediction, so all gates are known
  // before any track is updated; the association step then updates them.
  const ScanContext ctx{pd, pg, now, &explained};
  associate(gated_all, ctx);

  // 4. Track logic: terminate below P_T (or after coasting too long), confirm at P_C.
  {
    std::vector<Track> kept;
    kept.reserve(tracks_.size());
    // Lost from this scan on; eligible for re-use from the next scan (one message never
    // carries an ID both TERMINATED and CONFIRMED).
    std::vector<Lost> newly_lost;
    for (Track& t : tracks_) {
      const bool coasted = params_.max_coast_s > 0.0 &&
                           static_cast<double>(now - t.last_update_ns) * 1e-9 > params_.max_coast_s;
      ++t.updates;
      const bool grace = !t.confirmed && t.updates <= params_.termination_grace_scans;
      if ((t.existence() < params_.terminate_threshold && !grace) || coasted) {
        if (t.confirmed) {
          out.terminated.push_back(estimate(t, TrackStatus::kTerminated));
          if (params_.reinit_window_s > 0.0) newly_lost.push_back({t, now});
        }
        continue;
      }
      if (!t.confirmed && t.existence() >= params_.confirm_threshold) {
        t.confirmed = true;
        t.confirmed_ns = now;
        // A target seen again where a confirmed track was lost keeps that track's ID.
        if (!lost_.empty()) {
          const int k = lost_gate(H_ * t.x, H_ * t.P * H_.transpose());
          if (k >= 0) {
            const Track& l = lost_[static_cast<size_t>(k)].track;
            t.id = l.id;
            t.first_ns = l.first_ns;
            t.confirmed_ns = l.confirmed_ns;
            lost_.erase(lost_.begin() + k);
            ++out.tracks_reinitiated;
          }
        }
      }
      kept.push_back(std::move(t));
    }
    tracks_ = std::move(kept);
    for (Lost& l : newly_lost) lost_.push_back(std::move(l));
  }

  // 5. Merge duplicates: two tracks whose states are statistically the same.
  if ((params_.merge_threshold > 0.0 || params_.merge_speed_diff_mps > 0.0) && tracks_.size() > 1) {
    std::vector<uint8_t> dead(tracks_.size(), 0);
    // Which of two duplicates survives: confirmed first, then the one
    // confirmed earlier (keeps the ID the consumers already know), then the
    // more likely, then the older ID.
    auto better = [](const Track& a, const Track& b) {
      if (a.confirmed != b.confirmed) return a.confirmed;
      if (a.confirmed && a.confirmed_ns != b.confirmed_ns) return a.confirmed_ns < b.confirmed_ns;
      if (a.existence() != b.existence()) return a.existence() > b.existence();
      return a.id < b.id;
    };
    const double dmax = std::max(params_.merge_max_distance_m, params_.merge_distance_m);
    const double dmax2 = dmax * dmax;
    // Sweep in north order so only pairs within dmax in north are examined
    // (O(n log n) instead of O(n^2) when clutter starts many tracks).
    std::vector<size_t> order(tracks_.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(),
                     [&](size_t a, size_t b) { return tracks_[a].x(0) < tracks_[b].x(0); });
    for (size_t oi = 0; oi < order.size(); ++oi) {
      const size_t i = order[oi];
      if (dead[i]) continue;
      for (size_t oj = oi + 1; oj < order.size(); ++oj) {
        const size_t j = order[oj];
        if (tracks_[j].x(0) - tracks_[i].x(0) > dmax) break;
        if (dead[j] || dead[i]) continue;
        const Track& a = tracks_[i];
        const Track& b = tracks_[j];
        const double dn = a.x(0) - b.x(0), de = a.x(2) - b.x(2);
        if (dn * dn + de * de > dmax2) continue;
        const Vec4 d = a.x - b.x;
        const bool close =
            params_.merge_speed_diff_mps > 0.0 &&
            dn * dn + de * de < params_.merge_distance_m * params_.merge_distance_m &&
            std::hypot(d(1), d(3)) < params_.merge_speed_diff_mps;
        const bool same = params_.merge_threshold > 0.0 &&
                          d.dot((a.P + b.P).ldlt().solve(d)) < params_.merge_threshold;
        if (!close && !same) continue;
        const size_t loser = better(a, b) ? j : i;
        dead[loser] = 1;
        ++out.tracks_merged;
        if (tracks_[loser].confirmed) {
          out.terminated.push_back(estimate(tracks_[loser], TrackStatus::kTerminated));
        }
      }
    }
    std::vector<Track> kept;
    for (size_t i = 0; i < tracks_.size(); ++i) {
      if (!dead[i]) kept.push_back(std::move(tracks_[i]));
    }
    tracks_ = std::move(kept);
  }

  // 6. Single-point initiation from plots in no gate.
  {
    const double vvar = params_.max_speed_mps * params_.max_speed_mps / 3.0;
    const size_t cap = static_cast<size_t>(params_.max_tracks);
    size_t skipped = 0;
    // New tracks' positions and R, indexed on a grid so that the duplicate
    // check below stays O(plots) even when thousands of tracks start at once.
    std::vector<std::pair<Vec2, Mat2>> born;
    std::unordered_map<int64_t, std::vector<uint32_t>> born_cells;
    double born_max_trace = 0.0;
    const double bcell = params_.grid_cell_m;
    auto bkey = [&](double n, double e) {
      return (static_cast<int64_t>(std::floor(n / bcell)) << 32) ^
             (static_cast<int64_t>(std::floor(e / bcell)) & 0xffffffffLL);
    };
    for (uint32_t i : valid) {
      if (in_gate[i]) continue;
      const Plot& p = plots[i];
      const Vec2 z(p.north, p.east);
      const Mat2 R = measurement_cov(z, p);
      // Several plots of one echo (extended target) should start one track.
      bool dup = false;
      if (!born.empty()) {
        const double radius = std::sqrt(gamma_ * (R.trace() + born_max_trace));
        const auto i0 = static_cast<int64_t>(std::floor((z(0) - radius) / bcell));
        const auto i1 = static_cast<int64_t>(std::floor((z(0) + radius) / bcell));
        const auto j0 = static_cast<int64_t>(std::floor((z(1) - radius) / bcell));
        const auto j1 = static_cast<int64_t>(std::floor((z(1) + radius) / bcell));
        auto test = [&](uint32_t b) {
          const Vec2 d = z - born[b].first;
          return d.dot((R + born[b].second).inverse() * d) <= gamma_;
        };
        const double ncells = static_cast<double>(i1 - i0 + 1) * static_cast<double>(j1 - j0 + 1);
        if (ncells > static_cast<double>(born.size())) {
          // Huge gates (long range): checking every new track is cheaper.
          for (uint32_t b = 0; b < born.size() && !dup; ++b) dup = test(b);
        } else {
          for (int64_t ci = i0; ci <= i1 && !dup; ++ci) {
            for (int64_t cj = j0; cj <= j1 && !dup; ++cj) {
              auto it = born_cells.find((ci << 32) ^ (cj & 0xffffffffLL));
              if (it == born_cells.end()) continue;
              for (uint32_t b : it->second) {
                if (test(b)) {
                  dup = true;
                  break;
                }
              }
            }
          }
        }
      }
      if (dup) continue;
      if (tracks_.size() >= cap) {
        ++skipped;
        continue;
      }
      Track t;
      t.id = next_id_++;
      t.x = Vec4(p.north, 0.0, p.east, 0.0);
      t.P = Mat4::Zero();
      t.P(0, 0) = R(0, 0);
      t.P(0, 2) = t.P(2, 0) = R(0, 1);
      t.P(2, 2) = R(1, 1);
      t.P(1, 1) = t.P(3, 3) = vvar;
      if (imm_) {
        // Both modes start at the plot; the symmetric chain's stationary split.
        t.xm.fill(t.x);
        t.Pm.fill(t.P);
        t.mu.fill(1.0 / kModes);
      }
      double r0 = params_.initial_existence;
      if (params_.birth_density > 0.0) {
        const double b = params_.birth_density;
        r0 = pd * b / (lambda[i] + pd * b);
        r0 = std::min(r0, 0.5 * (params_.confirm_threshold + params_.initial_existence));
      }
      if (params_.reinit_existence > r0 && !lost_.empty() && lost_gate(z, R) >= 0) {
        r0 = params_.reinit_existence;
      }
      t.p_visible = r0;
      t.p_invisible = 0.0;
      t.first_ns = now;
      t.last_update_ns = now;
      tracks_.push_back(t);
      born_cells[bkey(z(0), z(1))].push_back(static_cast<uint32_t>(born.size()));
      born.emplace_back(z, R);
      born_max_trace = std::max(born_max_trace, R.trace());
      ++out.tracks_started;
    }
    if (skipped > 0) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "%zu unused plots started no track: max_tracks=%zu reached",
                    skipped, cap);
      out.rejections.emplace_back(buf);
    }
  }

  // 7. Teach the clutter map what the confirmed tracks did not explain.
  if (map_) {
    std::vector<ClutterMap::Hit> hits;
    hits.reserve(valid.size());
    for (uint32_t i : valid) {
      hits.push_back({plots[i].north, plots[i].east, std::clamp(1.0 - explained[i], 0.0, 1.0),
                      plots[i].sensor_north, plots[i].sensor_east});
    }
    map_->add_scan(now, dt > 0.0 ? dt : params_.markov_interval_s, hits);
  }

  // 8. Report, in ascending ID order.
  std::sort(tracks_.begin(), tracks_.end(),
            [](const Track& a, const Track& b) { return a.id < b.id; });
  for (const Track& t : tracks_) {
    if (t.confirmed) {
      out.confirmed.push_back(estimate(t, TrackStatus::kConfirmed));
    } else {
      out.preliminary.push_back(estimate(t, TrackStatus::kPreliminary));
    }
  }
  std::sort(out.terminated.begin(), out.terminated.end(),
            [](const TrackEstimate& a, const TrackEstimate& b) { return a.id < b.id; });
  return out;
}

}  // namespace pelorus::ipda
