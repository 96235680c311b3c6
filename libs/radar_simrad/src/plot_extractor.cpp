#include "pelorus/radar_simrad/plot_extractor.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace pelorus::radar_simrad {

namespace {

// First index in [i, n) whose sample is >= thr, or n. Nearly every cell of a spoke is below the
// detection floor, so the scan runs 16 cells at a time where SSE2 is there.
uint32_t next_at_least(const uint8_t* x, uint32_t i, uint32_t n, int thr) {
  if (thr <= 0) return i;
  if (thr > 255) return n;
#if defined(__SSE2__)
  const __m128i t = _mm_set1_epi8(char(uint8_t(thr)));
  for (; i + 16 <= n; i += 16) {
    const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(x + i));
    // max(v, t) == v  <=>  v >= t (unsigned)
    const int m = _mm_movemask_epi8(_mm_cmpeq_epi8(_mm_max_epu8(v, t), v));
    if (m) return i + uint32_t(__builtin_ctz(unsigned(m)));
  }
#endif
  for (; i < n; ++i)
    if (x[i] >= thr) return i;
  return n;
}

}  // namespace

PlotExtractor::PlotExtractor(ExtractorConfig cfg, uint32_t spokes_per_rev)
    : cfg_(std::move(cfg)), n_spokes_(std::max<uint32_t>(1, spokes_per_rev)) {
  size_t vertices = 0;
  for (auto& p : cfg_.land) p.update_bounds(), vertices += p.pts.size();
  if (vertices > cfg_.land_raster_min_vertices)
    raster_.build(cfg_.land, cfg_.land_margin_m, cfg_.land_raster_cell_m);
  cfg_.cfar_train = std::max(1, cfg_.cfar_train);
  cfg_.cfar_guard = std::max(0, cfg_.cfar_guard);
  cfg_.cfar_train_m = std::max(0.0, cfg_.cfar_train_m);
  cfg_.cfar_guard_m = std::max(0.0, cfg_.cfar_guard_m);
}

uint32_t PlotExtractor::find(uint32_t i) {
  while (blobs_[i].parent != i) {
    blobs_[i].parent = blobs_[blobs_[i].parent].parent;
    i = blobs_[i].parent;
  }
  return i;
}

void PlotExtractor::unite(uint32_t a, uint32_t b) {
  a = find(a), b = find(b);
  if (a == b) return;
  if (b < a) std::swap(a, b);  // keep the older blob as root: deterministic ids
  Blob &A = blobs_[a], &B = blobs_[b];
  A.w += B.w, A.wr += B.wr, A.ws += B.ws, A.wc += B.wc, A.wt += B.wt, A.wn += B.wn, A.we += B.we;
  A.r_min = std::min(A.r_min, B.r_min), A.r_max = std::max(A.r_max, B.r_max);
  const double d = wrap_pi(B.ref - A.ref);
  A.dmin = std::min(A.dmin, B.dmin + d), A.dmax = std::max(A.dmax, B.dmax + d);
  A.cell_m = std::max(A.cell_m, B.cell_m);
  A.cells += B.cells;
  A.approaching += B.approaching, A.receding += B.receding;
  A.doppler = A.doppler || B.doppler;
  A.speed_cms = std::max(A.speed_cms, B.speed_cms);
  B.parent = a;
}

void PlotExtractor::detect(const SpokeData& s) {
  const uint32_t n = s.count;
  const uint8_t* x = s.samples;
  mask_.assign(n, 0);
  const double cell = s.range_m / double(n);
  const uint32_t start = std::min<uint32_t>(n, uint32_t(std::ceil(cfg_.min_range_m / cell)));
  const int thr = cfg_.threshold;
  const int G = std::max(cfg_.cfar_guard, int(std::lround(cfg_.cfar_guard_m / cell)));
  const int T = std::max(cfg_.cfar_train, int(std::lround(cfg_.cfar_train_m / cell)));
  // Cheap test first: most cells are below the floor, and CFAR can only raise the bar.
  cand_.clear();
  for (uint32_t i = next_at_least(x, start, n, thr); i < n; i = next_at_least(x, i + 1, n, thr))
    cand_.push_back(i);
  if (cand_.empty()) return;
  // CA-CFAR window sums: from a prefix sum when many cells are candidates (land, clutter
  // banks), else summed per candidate (2T cells each). Both are exact integer sums.
  const bool use_prefix = cfg_.detector == ExtractorConfig::Detector::kCaCfar &&
                          uint64_t(cand_.size()) * uint64_t(2 * T) > n;
  if (use_prefix) {
    prefix_.resize(n + 1);
    prefix_[0] = 0;
    for (uint32_t i = 0; i < n; ++i) prefix_[i + 1] = prefix_[i] + x[i];
  }
  auto sum = [&](int64_t a, int64_t b) {
    if (use_prefix) return prefix_[b] - prefix_[a];
    uint32_t acc = 0;
    for (int64_t k = a; k < b; ++k) acc += x[k];
    return acc;
  };
  for (const uint32_t i : cand_) {
    if (cfg_.detector == ExtractorConfig::Detector::kThreshold) {
      mask_[i] = 1;
      continue;
    }
    const int64_t lo0 = std::max<int64_t>(0, int64_t(i) - G - T),
                  lo1 = std::max<int64_t>(0, int64_t(i) - G);
    const int64_t hi0 = std::min<int64_t>(n, int64_t(i) + G + 1),
                  hi1 = std::min<int64_t>(n, int64_t(i) + G + 1 + T);
    const int64_t cnt = (lo1 - lo0) + (hi1 - hi0);
    if (cnt <= 0) {
      mask_[i] = 1;
      continue;
    }
    double noise;
    if (cfg_.detector == ExtractorConfig::Detector::kCaCfar) {
      noise = double(sum(lo0, lo1) + sum(hi0, hi1)) / double(cnt);
    } else {
      window_.clear();
      for (int64_t k = lo0; k < lo1; ++k) window_.push_back(x[k]);
      for (int64_t k = hi0; k < hi1; ++k) window_.push_back(x[k]);
      auto nth =
          window_.begin() + long(std::clamp(cfg_.os_rank, 0.0, 1.0) * double(window_.size() - 1));
      std::nth_element(window_.begin(), nth, window_.end());
      noise = *nth;
    }
    if (x[i] > cfg_.cfar_scale * noise + cfg_.cfar_offset) mask_[i] = 1;
  }
  if (!cfg_.land.empty()) {
    const double c = std::cos(s.bearing_rad), sn = std::sin(s.bearing_rad);
    for (const uint32_t i : cand_) {
      if (!mask_[i]) continue;
      const double r = (i + 0.5) * cell;
      if (on_land(s.pose, r, s.bearing_rad, c, sn)) mask_[i] = 0;
    }
  }
}

bool PlotExtractor::on_land(const Pose& pose, double r, double b, double c, double sn) const {
  const double pn = pose.north_m + r * c, pe = pose.east_m + r * sn;
  const double m = cfg_.land_margin_m, a = cfg_.land_margin_rad;
  if (!raster_.empty()) {
    if (raster_.near(pn, pe)) return true;
    if (a > 0)
      for (double f : {-1.0, -0.5, 0.5, 1.0}) {
        const double bb = b + f * a;
        if (raster_.inside(pose.north_m + r * std::cos(bb), pose.east_m + r * std::sin(bb)))
          return true;
      }
    return false;
  }
  for (const auto& poly : cfg_.land) {
    // Cheap reject: outside the polygon's box grown by both margins.
    const double grow = m + r * a;
    if (pn < poly.min_n - grow || pn > poly.max_n + grow || pe < poly.min_e - grow ||
        pe > poly.max_e + grow)
      continue;
    if (poly.contains(pn, pe)) return true;
    if (m > 0 && poly.distance_to_edge(pn, pe) <= m) return true;
    if (a > 0) {
      for (double f : {-1.0, -0.5, 0.5, 1.0}) {
        const double bb = b + f * a;
        if (poly.contains(pose.north_m + r * std::cos(bb), pose.east_m + r * std::sin(bb)))
          return true;
      }
    }
  }
  return false;
}

void PlotExtractor::connect(const std::vector<Run>& prev, std::vector<Run>& cur) {
  size_t i = 0, j = 0;
  while (i < prev.size() && j < cur.size()) {
    // [b, e) ranges touching diagonally count as connected (8-connectivity).
    if (cur[j].b <= prev[i].e && prev[i].b <= cur[j].e &&
        (!cfg_.doppler_split || cur[j].moving == prev[i].moving))
      unite(prev[i].blob, cur[j].blob);
    if (prev[i].e < cur[j].e)
      ++i;
    else
      ++j;
  }
}

void PlotExtractor::add_spoke(const SpokeData& s) {
  if (!s.samples || s.count == 0 || !(s.range_m > 0)) return;
  if (spokes_ == 0) t0_ = s.stamp_ns;
  ++spokes_;
  detect(s);
  const double cell = s.range_m / double(s.count);
  cur_runs_.clear();
  const double sb = std::sin(s.bearing_rad), cb = std::cos(s.bearing_rad);
  const double dt = double(s.stamp_ns - t0_);
  const bool dop = s.doppler != DopplerMode::kOff;
  auto dclass = [&](uint32_t k) {
    return dop ? doppler_class(uint8_t(s.samples[k] / 17), s.doppler) : DopplerClass::kNone;
  };
  for (uint32_t i = 0; i < s.count;) {
    if (!mask_[i]) {
      // Skip to the next detection (memchr scans many cells per instruction).
      const void* hit = std::memchr(mask_.data() + i, 1, s.count - i);
      if (!hit) break;
      i = uint32_t(static_cast<const uint8_t*>(hit) - mask_.data());
    }
    uint32_t e = i;
    Blob b;
    b.parent = uint32_t(blobs_.size());
    b.ref = s.bearing_rad;
    b.cell_m = cell;
    b.doppler = dop;
    b.speed_cms = dop ? s.doppler_speed_cms : 0;
    const bool split = dop && cfg_.doppler_split;
    const uint8_t moving = dclass(i) != DopplerClass::kNone ? 1 : 0;
    while (e < s.count && mask_[e]) {
      const DopplerClass k = dclass(e);
      if (split && (k != DopplerClass::kNone ? 1 : 0) != moving) break;
      b.approaching += k == DopplerClass::kApproaching;
      b.receding += k == DopplerClass::kReceding;
      const double w = double(s.samples[e]);
      const double r = (e + 0.5) * cell;
      b.w += w, b.wr += w * r;
      b.r_min = std::min(b.r_min, r), b.r_max = std::max(b.r_max, r);
      ++b.cells;
      ++e;
    }
    b.ws = b.w * sb, b.wc = b.w * cb, b.wt = b.w * dt;
    b.wn = b.w * s.pose.north_m, b.we = b.w * s.pose.east_m;
    hits_ += b.cells;
    cur_runs_.push_back({i, e, b.parent, split ? moving : uint8_t(0)});
    blobs_.push_back(b);
    i = e;
  }
  if (have_prev_) {
    const uint32_t gap = (s.index + n_spokes_ - prev_index_) % n_spokes_;
    if (gap > 0 && gap <= cfg_.max_spoke_gap && s.range_m == prev_range_)
      connect(prev_runs_, cur_runs_);
  } else {
    first_runs_ = cur_runs_;
    first_index_ = s.index;
    first_range_ = s.range_m;
  }
  std::swap(prev_runs_, cur_runs_);
  prev_index_ = s.index;
  prev_range_ = s.range_m;
  have_prev_ = true;
}

std::vector<Plot> PlotExtractor::finish_revolution() {
  std::vector<Plot> plots;
  if (have_prev_ && spokes_ > 1) {
    const uint32_t gap = (first_index_ + n_spokes_ - prev_index_) % n_spokes_;
    if (gap > 0 && gap <= cfg_.max_spoke_gap && first_range_ == prev_range_)
      connect(prev_runs_, first_runs_);
  }
  const double spoke_w = 2 * std::numbers::pi / n_spokes_;
  for (uint32_t i = 0; i < blobs_.size(); ++i) {
    if (find(i) != i) continue;
    const Blob& b = blobs_[i];
    if (b.cells < cfg_.min_cells || b.cells > cfg_.max_cells || !(b.w > 0)) continue;
    Plot p;
    p.range_m = b.wr / b.w;
    p.bearing_rad = wrap_2pi(std::atan2(b.ws, b.wc));
    p.extent_range_m = b.r_max - b.r_min + b.cell_m;
    p.extent_cross_m = (b.dmax - b.dmin + spoke_w) * p.range_m;
    if (p.extent_range_m > cfg_.max_extent_range_m) continue;
    p.stamp_ns = t0_ + int64_t(std::llround(b.wt / b.w));
    p.sensor_north_m = b.wn / b.w;
    p.sensor_east_m = b.we / b.w;
    p.north_m = p.sensor_north_m + p.range_m * std::cos(p.bearing_rad);
    p.east_m = p.sensor_east_m + p.range_m * std::sin(p.bearing_rad);
    p.sigma_range_m = cfg_.sigma_range_m;
    p.sigma_bearing_rad = cfg_.sigma_bearing_rad;
    polar_to_ne_cov(p.range_m, p.bearing_rad, p.sigma_range_m, p.sigma_bearing_rad,
                    cfg_.cov_floor_m2, p.cov_ne);
    p.amplitude = b.w / (255.0 * b.cells);
    p.cells = b.cells;
    if (b.doppler) {
      p.flags |= kPlotFlagDopplerMeasured | speed_bits(b.speed_cms);
      const uint32_t moving = b.approaching + b.receding;
      if (moving > 0 && double(moving) >= cfg_.doppler_min_fraction * double(b.cells))
        p.flags |= b.approaching >= b.receding ? kPlotFlagApproaching : kPlotFlagReceding;
      const bool is_moving = p.doppler() != DopplerClass::kNone;
      if (cfg_.doppler_keep == ExtractorConfig::DopplerKeep::kMoving && !is_moving) continue;
      if (cfg_.doppler_keep == ExtractorConfig::DopplerKeep::kStatic && is_moving) continue;
    }
    plots.push_back(p);
  }
  std::sort(plots.begin(), plots.end(),
            [](const Plot& a, const Plot& b) { return a.bearing_rad < b.bearing_rad; });
  blobs_.clear();
  prev_runs_.clear();
  first_runs_.clear();
  have_prev_ = false;
  spokes_ = 0;
  hits_ = 0;
  return plots;
}

}  // namespace pelorus::radar_simrad
