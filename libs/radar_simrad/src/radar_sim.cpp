#include "pelorus/radar_simrad/radar_sim.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace pelorus::radar_simrad {
namespace {

uint64_t splitmix(uint64_t& x) {
  uint64_t z = (x += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}
constexpr double kPi = std::numbers::pi;

}  // namespace

Rng::Rng(uint64_t seed) {
  for (auto& s : s_) s = splitmix(seed);
}

double Rng::normal() {
  if (have_spare_) {
    have_spare_ = false;
    return spare_;
  }
  const double u = uniform_pos(), v = uniform();
  const double m = std::sqrt(-2.0 * std::log(u));
  spare_ = m * std::sin(2 * kPi * v);
  have_spare_ = true;
  return m * std::cos(2 * kPi * v);
}

double Rng::gamma(double k) {
  if (!(k > 0)) return 0.0;
  if (k < 1) return gamma(k + 1) * std::pow(uniform_pos(), 1.0 / k);
  // Marsaglia-Tsang.
  const double d = k - 1.0 / 3.0, c = 1.0 / std::sqrt(9 * d);
  while (true) {
    double x, v;
    do {
      x = normal();
      v = 1 + c * x;
    } while (v <= 0);
    v = v * v * v;
    const double u = uniform_pos();
    if (u < 1 - 0.0331 * x * x * x * x || std::log(u) < 0.5 * x * x + d * (1 - v + std::log(v)))
      return d * v;
  }
}

uint32_t Rng::poisson(double mean) {
  if (!(mean > 0)) return 0;
  if (mean > 50) {  // normal approximation keeps the cost bounded for big areas
    const double x = std::round(mean + std::sqrt(mean) * normal());
    return x < 0 ? 0 : uint32_t(x);
  }
  const double l = std::exp(-mean);
  uint32_t k = 0;
  double p = uniform_pos();
  while (p > l) {
    ++k;
    p *= uniform_pos();
  }
  return k;
}

bool any_loss(std::span<const TrackLoss> losses, uint32_t id, int64_t t_ns) {
  for (const auto& l : losses)
    if (l.covers(id, t_ns)) return true;
  return false;
}

std::vector<TrackLoss> parse_track_loss(const std::string& text) {
  std::vector<TrackLoss> out;
  size_t pos = 0;
  while (pos < text.size()) {
    size_t end = text.find(',', pos);
    if (end == std::string::npos) end = text.size();
    const std::string item = text.substr(pos, end - pos);
    pos = end + 1;
    if (item.find_first_not_of(" \t") == std::string::npos) continue;
    double v[3];
    size_t p = 0;
    bool ok = true;
    for (int k = 0; k < 3 && ok; ++k) {
      const size_t q = k < 2 ? item.find(':', p) : item.size();
      if (q == std::string::npos) {
        ok = false;
        break;
      }
      const std::string f = item.substr(p, q - p);
      char* e = nullptr;
      v[k] = std::strtod(f.c_str(), &e);
      ok = !f.empty() && e && *e == 0 && std::isfinite(v[k]) && v[k] >= 0;
      p = q + 1;
    }
    if (ok && (v[0] != std::floor(v[0]) || v[0] > 4294967295.0)) ok = false;
    if (!ok)
      throw std::invalid_argument("track loss '" + item +
                                  "': expected TARGET_ID:START_S:DURATION_S (numbers >= 0, the "
                                  "id an integer, 0 = every target)");
    TrackLoss l;
    l.target_id = uint32_t(v[0]);
    l.start_ns = int64_t(std::llround(v[1] * 1e9));
    l.end_ns = l.start_ns + int64_t(std::llround(v[2] * 1e9));
    out.push_back(l);
  }
  return out;
}

FalseEchoes::FalseEchoes(FalseEchoConfig cfg, uint64_t seed)
    : cfg_(cfg), rng_(seed ^ 0xFA15EEC0u) {  // own stream: the knob leaves the rest unchanged
  cfg_.scans = std::max<uint32_t>(1, cfg_.scans);
}

void FalseEchoes::new_scan(uint64_t scan, const Pose& own, double radar_range_m) {
  std::erase_if(echoes_, [&](const Echo& e) { return e.last_scan < scan; });
  if (!(cfg_.per_scan > 0)) return;
  const double r1 =
      cfg_.max_range_m > 0 ? std::min(cfg_.max_range_m, radar_range_m) : radar_range_m;
  const double r0 = std::min(std::max(cfg_.min_range_m, 0.0), r1);
  const uint32_t n = rng_.poisson(cfg_.per_scan);
  for (uint32_t i = 0; i < n; ++i) {
    const double r = std::sqrt(r0 * r0 + rng_.uniform() * (r1 * r1 - r0 * r0));
    const double b = 2 * kPi * rng_.uniform();
    echoes_.push_back(
        {own.north_m + r * std::cos(b), own.east_m + r * std::sin(b), scan + cfg_.scans - 1});
  }
}

Pose OwnMotion::at(int64_t t_ns) const {
  const double dt = double(t_ns - stamp_ns) * 1e-9;
  return Pose{pose.north_m + v_north_mps * dt, pose.east_m + v_east_mps * dt,
              wrap_pi(pose.heading_rad + yaw_rate_radps * dt)};
}

// ---- spoke simulator ----------------------------------------------------------------------

SpokeSimulator::SpokeSimulator(SpokeSimConfig cfg)
    : cfg_(std::move(cfg)), rng_(cfg_.seed), false_(cfg_.false_echoes, cfg_.seed) {
  cfg_.spokes_per_rev = std::max<uint32_t>(1, cfg_.spokes_per_rev);
  cfg_.samples = std::clamp<uint32_t>(cfg_.samples, 1, kSamplesPerSpoke);
  auto [large, small] = encode_range_gen3(cfg_.range_m);
  range_m_ = range_gen3_m(large, small);
  pulse_m_ = std::clamp(cfg_.pulse_per_range * range_m_, cfg_.pulse_min_m, cfg_.pulse_max_m);
  for (auto& p : cfg_.land) p.update_bounds();
  power_.resize(cfg_.samples);
  for (int k = 0; k < 16; ++k) {
    const double lin = std::pow(10.0, (cfg_.level_offset_db + k * cfg_.db_per_level) / 10.0);
    noise_cdf_[k] = k == 15 ? 1.0 : 1.0 - std::exp(-lin);
    // uniform() >= cdf  <=>  (next() >> 11) >= ceil(cdf * 2^53): the same draw, no double math.
    noise_u53_[k] = uint64_t(std::ceil(noise_cdf_[k] * 0x1.0p53));
    // level >= k  <=>  10 log10(P) >= offset + (k - 1) step: thresholds instead of a log10.
    level_min_p_[k] =
        k == 0 ? 0.0 : std::pow(10.0, (cfg_.level_offset_db + (k - 1) * cfg_.db_per_level) / 10.0);
  }
  // Per-cell mean clutter-to-noise and auto-sea gain (functions of the configuration only).
  clutter_mean_.assign(cfg_.samples, 0.0);
  clutter_gain_.assign(cfg_.samples, 1.0);
  if (cfg_.sea_state > 0) {
    const double cell = range_m_ / cfg_.samples;
    const double cnr_db = cfg_.clutter_ref_db + cfg_.clutter_db_per_state * cfg_.sea_state;
    const double cnr_ref = std::pow(10.0, cnr_db / 10.0);
    const double residual = std::pow(10.0, cfg_.auto_sea_residual_db * cfg_.sea_state / 10.0);
    for (uint32_t k = 0; k < cfg_.samples; ++k) {
      const double x = std::max((k + 0.5) * cell, 200.0) / 500.0;
      const double mean = cnr_ref / (x * x * x);
      clutter_mean_[k] = mean;
      if (cfg_.auto_sea && mean > residual) clutter_gain_[k] = (1.0 + residual) / (1.0 + mean);
    }
  }
  if (cfg_.noise_table_size > 0) {
    // Own stream: the table is a function of the seed only. Each entry is one speckle draw
    // (exponential power / noise); the level table is its video level without signal.
    Rng tr(cfg_.seed ^ 0x401531AB1Eull);
    const size_t size = size_t(cfg_.noise_table_size) + cfg_.samples;
    speckle_table_.resize(size);
    noise_table_.resize(size);
    for (size_t i = 0; i < size; ++i) {
      const double e = tr.exponential();
      speckle_table_[i] = float(e);
      uint8_t lv = 0;
      while (lv < 15 && double(speckle_table_[i]) >= level_min_p_[lv + 1]) ++lv;
      noise_table_[i] = lv;
    }
  }
}

void SpokeSimulator::set_targets(int64_t stamp_ns, std::vector<SimTarget> targets) {
  targets_ns_ = stamp_ns;
  targets_ = std::move(targets);
}

void SpokeSimulator::start(int64_t t0_ns) {
  t0_ = t0_ns;
  started_ = true;
  next_spoke_ = 0;
  rev_ = UINT64_MAX;
}

int64_t SpokeSimulator::spoke_time(uint64_t k) const {
  const double per_spoke_ns = cfg_.period_s * 1e9 / double(cfg_.spokes_per_rev);
  return t0_ + int64_t(std::llround(double(k) * per_spoke_ns));
}

void SpokeSimulator::render_spoke(uint32_t idx, int64_t t_ns, uint8_t* out) {
  const uint32_t n = cfg_.samples;
  const double cell = range_m_ / n;
  const Pose pose = own_.at(t_ns);
  const double beam = wrap_2pi(pose.heading_rad + 2 * kPi * idx / cfg_.spokes_per_rev);
  std::fill(power_.begin(), power_.end(), 0.0f);
  const bool dop = cfg_.doppler != DopplerMode::kOff;
  if (dop) {
    power_app_.assign(power_.size(), 0.0f);
    power_rec_.assign(power_.size(), 0.0f);
  }
  bool any_signal = false;
  // Cells [sig_lo, sig_hi) are the only ones a target, echo or land may have given power: the
  // signal-free rest of the spoke needs no per-cell test.
  uint32_t sig_lo = n, sig_hi = 0;
  auto touch = [&](int k0, int k1) {  // [k0, k1)
    if (k0 >= k1) return;
    sig_lo = std::min(sig_lo, uint32_t(k0));
    sig_hi = std::max(sig_hi, uint32_t(k1));
  };

  // Visibility per target is drawn once per revolution, in target order, so it is a function
  // of the seed and the truth sequence only.
  const uint64_t rev = uint64_t((t_ns - t0_) / std::max<int64_t>(1, int64_t(cfg_.period_s * 1e9)));
  auto draw = [&](size_t j) {
    visible_[j] = rng_.uniform() < cfg_.p_d;
    const double a = rng_.normal(), b = rng_.normal();
    jitter_r_[j] = cfg_.range_jitter_m * a;
    jitter_b_[j] = cfg_.bearing_jitter_rad * b;
  };
  if (rev != rev_) {
    rev_ = rev;
    visible_.assign(targets_.size(), 0);
    jitter_r_.assign(targets_.size(), 0.0);
    jitter_b_.assign(targets_.size(), 0.0);
    for (size_t j = 0; j < targets_.size(); ++j) draw(j);
    false_.new_scan(rev, pose, range_m_);
  }
  if (visible_.size() != targets_.size()) {
    // The truth changed size mid-revolution: draw for the newcomers only.
    const size_t old = visible_.size();
    visible_.resize(targets_.size());
    jitter_r_.resize(targets_.size());
    jitter_b_.resize(targets_.size());
    for (size_t j = old; j < targets_.size(); ++j) draw(j);
  }

  // Targets: scatterer grid over the hull, two-way Gaussian beam, Gaussian range response.
  const double snr_1km = std::pow(10.0, cfg_.target_snr_db_1km / 10.0);
  const double sig_p = std::max(pulse_m_ / 2.355, 0.5 * cell);
  const double bw = std::max(cfg_.beamwidth_rad, 1e-4);
  const double dt_t = double(t_ns - targets_ns_) * 1e-9;
  // One point scatterer of relative strength `per` (1 = 20 m^2) at (pn, pe) from the antenna.
  auto scatter = [&](double pn, double pe, double per, float* dpw = nullptr) {
    const double r = std::hypot(pn, pe);
    if (r >= range_m_ || r < 1.0) return;
    const double d = wrap_pi(beam - std::atan2(pe, pn)) / bw;
    const double g2 = std::exp(-8.0 * std::numbers::ln2 * d * d);
    if (g2 < 1e-4) return;
    const double rk = r / 1000.0;
    const double s = snr_1km * per * g2 / (rk * rk * rk * rk);
    const int c0 = std::max(0, int((r - 3 * sig_p) / cell));
    const int c1 = std::min(int(n) - 1, int((r + 3 * sig_p) / cell));
    touch(c0, c1 + 1);
    for (int k = c0; k <= c1; ++k) {
      const double x = ((k + 0.5) * cell - r) / sig_p;
      const float add = float(s * std::exp(-0.5 * x * x));
      power_[k] += add;
      if (dpw) dpw[k] += add;
    }
    any_signal = true;
  };
  for (size_t j = 0; j < targets_.size(); ++j) {
    if (!visible_[j]) continue;
    const SimTarget& tg = targets_[j];
    if (!cfg_.track_loss.empty() && any_loss(cfg_.track_loss, tg.id, t_ns)) continue;
    double cn = tg.north_m + tg.v_north_mps * dt_t - pose.north_m;
    double ce = tg.east_m + tg.v_east_mps * dt_t - pose.east_m;
    if (jitter_r_[j] != 0.0 || jitter_b_[j] != 0.0) {
      const double r0 = std::max(1.0, std::hypot(cn, ce) + jitter_r_[j]);
      const double b0 = std::atan2(ce, cn) + jitter_b_[j];
      cn = r0 * std::cos(b0);
      ce = r0 * std::sin(b0);
    }
    const double R = std::hypot(cn, ce);
    const double L = std::max(tg.length_m, 0.5), W = std::max(tg.width_m, 0.5);
    if (R > range_m_ + L || R < 1.0) continue;
    const double half = std::atan2(0.5 * std::hypot(L, W), R) + 1.5 * bw;
    if (std::abs(wrap_pi(beam - std::atan2(ce, cn))) > half) continue;
    const int nl = std::clamp(int(std::ceil(L / 3.0)), 1, 24);
    const int nw = std::clamp(int(std::ceil(W / 3.0)), 1, 8);
    const double rcs = std::max(1.0, 0.5 * L * W);
    const double per = rcs / 20.0 / (nl * nw);
    const double ch = std::cos(tg.heading_rad), sh = std::sin(tg.heading_rad);
    float* dpw = nullptr;
    if (dop) {
      // Radial speed over ground (the HALO removes own motion with the MFD's SOG/COG).
      const double vr = (tg.v_north_mps * cn + tg.v_east_mps * ce) / R;
      if (vr < -cfg_.doppler_speed_mps) dpw = power_app_.data();
      if (vr > cfg_.doppler_speed_mps && cfg_.doppler == DopplerMode::kBoth)
        dpw = power_rec_.data();
    }
    for (int a = 0; a < nl; ++a) {
      const double u = nl == 1 ? 0.0 : L * (double(a) / (nl - 1) - 0.5);
      for (int b = 0; b < nw; ++b) {
        const double v = nw == 1 ? 0.0 : W * (double(b) / (nw - 1) - 0.5);
        scatter(cn + u * ch - v * sh, ce + u * sh + v * ch, per, dpw);
      }
    }
  }
  // A cheap, conservative test before the exact one: an echo more than the half window (plus a
  // margin far above rounding) off the beam, judged by the dot product with the beam direction,
  // cannot pass the atan2 test below, so most echoes of a spoke cost no atan2.
  const double echo_half = 1.5 * bw;
  const bool echo_prefilter = echo_half + 1e-6 < 0.5 * kPi - 1e-3;
  const double beam_c = std::cos(beam), beam_s = std::sin(beam);
  const double echo_c = echo_prefilter ? std::cos(echo_half + 1e-6) : 0.0;
  const double echo_c2 = echo_c * echo_c;
  for (const auto& e : false_.echoes()) {
    const double cn = e.north_m - pose.north_m, ce = e.east_m - pose.east_m;
    if (echo_prefilter) {
      const double dot = cn * beam_c + ce * beam_s;
      if (dot < 0 || dot * dot < echo_c2 * (cn * cn + ce * ce)) continue;
    }
    if (std::abs(wrap_pi(beam - std::atan2(ce, cn))) > echo_half) continue;
    scatter(cn, ce, cfg_.false_echo_rcs_m2 / 20.0);
  }

  // Land: fill the parts of the beam that lie inside a polygon.
  if (!cfg_.land.empty()) {
    const double land_1km = std::pow(10.0, cfg_.land_snr_db_1km / 10.0);
    for (const auto& poly : cfg_.land) {
      crossings_.clear();
      poly.ray_crossings(pose.north_m, pose.east_m, beam, crossings_);
      std::sort(crossings_.begin(), crossings_.end());
      bool inside = poly.contains(pose.north_m, pose.east_m);
      double from = 0;
      crossings_.push_back(1e18);
      for (double c : crossings_) {
        if (inside) {
          const int k0 = std::max(0, int(from / cell)),
                    k1 = std::min(int(n), int(std::ceil(c / cell)));
          touch(k0, k1);
          for (int k = k0; k < k1; ++k) {
            const double rk = std::max((k + 0.5) * cell, 1.0) / 1000.0;
            power_[k] += float(land_1km / (rk * rk * rk) * rng_.gamma(2.0) * 0.5);
            any_signal = true;
          }
        }
        inside = !inside;
        from = c;
        if (from > range_m_) break;
      }
    }
  }

  // Sea clutter: mean clutter-to-noise falls as r^-3 from 500 m; texture per 8-cell patch.
  double cnr_ref = 0.0, nu = 0.0;
  const double residual = std::pow(10.0, cfg_.auto_sea_residual_db * cfg_.sea_state / 10.0);
  int clutter_end = 0;
  if (cfg_.sea_state > 0) {
    const double cnr_db = cfg_.clutter_ref_db + cfg_.clutter_db_per_state * cfg_.sea_state;
    cnr_ref = std::pow(10.0, cnr_db / 10.0);
    const double r_end = 500.0 * std::pow(10.0, (cnr_db + 10.0) / 30.0);
    clutter_end = std::min<int>(int(n), int(r_end / cell) + 1);
    nu = cfg_.k_distributed ? std::max(0.2, 10.0 / std::pow(cfg_.sea_state, 1.5)) : 0.0;
  }
  // The loops below are the simulator's hot spot (~1000 cells per spoke, ~730 spokes per
  // simulated second). They work on local copies: `out` is a byte pointer and may alias any
  // member, so through `this` the compiler would store and reload the generator state at every
  // cell; in the noise-only stretch the state lives in locals (registers) and is handed back to
  // rng_ around the rare calls that need the full generator. The sequence of draws is the same.
  const float* pw = power_.data();
  const std::array<uint64_t, 16> u53 = noise_u53_;
  const std::array<double, 16> pmin = level_min_p_;
  auto level_of = [&](double p) -> uint8_t {
    uint8_t lv = 0;
    while (lv < 15 && p >= pmin[lv + 1]) ++lv;
    return lv;
  };
  // Noise only: the quantised level drawn directly from its distribution. Levels >= 2 have
  // probability ~3 %, so the first two comparisons are branch-free and the rest is rare.
  auto noise_level = [&](uint64_t raw) -> uint8_t {
    const uint64_t u = raw >> 11;
    uint8_t lv = uint8_t(u >= u53[0]) + uint8_t(u >= u53[1]);
    if (lv == 2)
      while (lv < 15 && u >= u53[lv]) ++lv;
    return lv;
  };
  double texture = 1.0;
  const uint32_t kc = uint32_t(std::clamp<int>(clutter_end, 0, int(n)));
  if (!noise_table_.empty()) {
    // Table path: one draw per spoke for the offset, the clutter texture per 8-cell patch from
    // the main generator; every cell's speckle is the table entry at its index, so cells do not
    // depend on each other (a false echo changes only its own cells).
    const size_t off = size_t(rng_.next() % cfg_.noise_table_size);
    const uint8_t* nt = noise_table_.data() + off;
    const float* et = speckle_table_.data() + off;
    for (uint32_t k = 0; k < kc; ++k) {
      if (k % 8 == 0) texture = nu > 0 ? rng_.gamma(nu) / nu : 1.0;
      const double clutter = clutter_mean_[k] * texture;
      if (clutter == 0.0 && pw[k] == 0.0f) {
        out[k] = nt[k];
        continue;
      }
      out[k] = level_of(clutter_gain_[k] * ((1.0 + clutter) * double(et[k]) + pw[k]));
    }
    std::copy(nt + kc, nt + n, out + kc);
    for (uint32_t k = std::max(kc, sig_lo); k < sig_hi; ++k)
      if (pw[k] != 0.0f) out[k] = level_of(double(et[k]) + pw[k]);
  } else {
    for (uint32_t k = 0; k < kc; ++k) {
      const double r = (k + 0.5) * cell;
      if (k % 8 == 0) texture = nu > 0 ? rng_.gamma(nu) / nu : 1.0;
      const double x = std::max(r, 200.0) / 500.0;
      const double mean = cnr_ref / (x * x * x);
      const double clutter = mean * texture;
      const double gain =
          (cfg_.auto_sea && mean > residual) ? (1.0 + residual) / (1.0 + mean) : 1.0;
      if (clutter == 0.0 && pw[k] == 0.0f) {
        out[k] = noise_level(rng_.next());
        continue;
      }
      out[k] = level_of(gain * ((1.0 + clutter) * rng_.exponential() + pw[k]));
    }
    std::array<uint64_t, 4> st = rng_.state();
    for (uint32_t k = kc; k < n; ++k) {
      if (pw[k] == 0.0f) {
        out[k] = noise_level(Rng::next(st));
        continue;
      }
      rng_.set_state(st);
      out[k] = level_of(rng_.exponential() + pw[k]);
      st = rng_.state();
    }
    rng_.set_state(st);
  }
  if (dop) {
    for (uint32_t k = 0; k < n; ++k) {
      if (out[k] > 13) out[k] = 13;
      if (out[k] < cfg_.doppler_min_level || power_[k] <= 0.0f) continue;
      if (power_app_[k] > 0.5f * power_[k])
        out[k] = kDopplerApproachingLevel;
      else if (power_rec_[k] > 0.5f * power_[k])
        out[k] = kDopplerRecedingLevel;
    }
  }
  // Main bang: the transmitter leaks into the first metres of every spoke.
  for (uint32_t k = 0; k < n && (k + 0.5) * cell < 12.0; ++k) out[k] = dop ? 13 : 15;
  (void)any_signal;
}

void SpokeSimulator::render_until(int64_t t_ns, const FrameFn& fn, uint32_t frame_spokes) {
  if (!started_) start(t_ns);
  frame_spokes = std::clamp<uint32_t>(frame_spokes, 1, kMaxSpokesPerFrame);
  const uint32_t n = cfg_.samples;
  lines_.resize(size_t(frame_spokes) * kSamplesPerSpoke);
  std::vector<SpokeIn> spokes(frame_spokes);
  std::vector<int64_t> stamps(frame_spokes);
  // Whole frames only, like the real radar: a frame goes out when its last line is due.
  while (spoke_time(next_spoke_ + frame_spokes - 1) <= t_ns) {
    for (uint32_t i = 0; i < frame_spokes; ++i) {
      const uint64_t k = next_spoke_ + i;
      const uint32_t idx = uint32_t(k % cfg_.spokes_per_rev);
      const int64_t t = spoke_time(k);
      uint8_t* line = lines_.data() + size_t(i) * kSamplesPerSpoke;
      std::fill(line + n, line + kSamplesPerSpoke, 0);
      render_spoke(idx, t, line);
      SpokeIn& s = spokes[i];
      s.angle_raw =
          uint16_t((uint64_t(idx) * kRawAnglesPerRev / cfg_.spokes_per_rev) % kRawAnglesPerRev);
      if (cfg_.send_heading) {
        const double h = wrap_2pi(own_.at(t).heading_rad);
        s.heading_raw = uint16_t(uint32_t(std::lround(h / (2 * kPi) * kRawAnglesPerRev)) & 0x0FFF) |
                        kHeadingTrueFlag;
      } else {
        s.heading_raw = 0x8000;
      }
      s.range_m = range_m_;
      s.scan_number = uint16_t(k);
      s.samples = line;
      stamps[i] = t;
    }
    next_spoke_ += frame_spokes;
    fn(spokes, stamps);
  }
}

// ---- plot simulator -----------------------------------------------------------------------

PlotSimulator::PlotSimulator(PlotSimConfig cfg)
    : cfg_(std::move(cfg)),
      rng_(cfg_.seed),
      false_(cfg_.false_echoes, cfg_.seed),
      false_noise_(cfg_.seed ^ 0x0DDBA11u) {}

Plot PlotSimulator::make_plot(int64_t t, const Pose& own, double r, double b) const {
  Plot p;
  p.stamp_ns = t;
  p.range_m = r;
  p.bearing_rad = wrap_2pi(b);
  p.sigma_range_m = cfg_.sigma_range_m;
  p.sigma_bearing_rad = cfg_.sigma_bearing_rad;
  p.sensor_north_m = own.north_m;
  p.sensor_east_m = own.east_m;
  p.north_m = own.north_m + r * std::cos(b);
  p.east_m = own.east_m + r * std::sin(b);
  polar_to_ne_cov(r, b, p.sigma_range_m, p.sigma_bearing_rad, cfg_.cov_floor_m2, p.cov_ne);
  p.cells = 1;
  return p;
}

std::vector<Plot> PlotSimulator::scan(int64_t t, const Pose& own,
                                      std::span<const SimTarget> targets) {
  std::vector<Plot> out;
  for (const SimTarget& tg : targets) {
    const double dn = tg.north_m - own.north_m, de = tg.east_m - own.east_m;
    const double r = std::hypot(dn, de);
    // Draw for every target, in range or not, so one target's geometry does not shift the
    // random stream of the others.
    const double u = rng_.uniform();
    const double nr = rng_.normal(), nb = rng_.normal();
    if (r < cfg_.min_range_m || r > cfg_.max_range_m || u >= cfg_.p_d) continue;
    if (!cfg_.track_loss.empty() && any_loss(cfg_.track_loss, tg.id, t)) continue;
    const double ks = cfg_.noise_scale;
    const double rm = std::max(0.0, r + ks * cfg_.sigma_range_m * nr);
    Plot p = make_plot(t, own, rm, std::atan2(de, dn) + ks * cfg_.sigma_bearing_rad * nb);
    p.extent_range_m = tg.length_m;
    p.extent_cross_m = tg.width_m;
    p.amplitude = 1.0;
    out.push_back(p);
  }
  const double r0 = cfg_.min_range_m, r1 = std::max(cfg_.max_range_m, r0);
  const double area_km2 = kPi * (r1 * r1 - r0 * r0) * 1e-6;
  const uint32_t nc = rng_.poisson(cfg_.clutter_per_km2 * area_km2);
  for (uint32_t i = 0; i < nc; ++i) {
    const double r = std::sqrt(r0 * r0 + rng_.uniform() * (r1 * r1 - r0 * r0));
    const double b = 2 * kPi * rng_.uniform();
    Plot p = make_plot(t, own, r, b);
    p.amplitude = 0.5;
    out.push_back(p);
  }
  // Persistent false echoes: measured like a target, so a tracker can confirm them.
  false_.new_scan(scan_++, own, cfg_.max_range_m);
  for (const auto& e : false_.echoes()) {
    const double dn = e.north_m - own.north_m, de = e.east_m - own.east_m;
    const double r = std::hypot(dn, de);
    const double nr = false_noise_.normal(), nb = false_noise_.normal();
    if (r < cfg_.min_range_m || r > cfg_.max_range_m) continue;
    const double ks = cfg_.noise_scale;
    Plot p = make_plot(t, own, std::max(0.0, r + ks * cfg_.sigma_range_m * nr),
                       std::atan2(de, dn) + ks * cfg_.sigma_bearing_rad * nb);
    p.amplitude = 0.25;
    out.push_back(p);
  }
  return out;
}

}  // namespace pelorus::radar_simrad
