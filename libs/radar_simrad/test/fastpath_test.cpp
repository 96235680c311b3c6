// The spoke path's fast code (vectorised 4-bit pack/unpack, candidate-driven CFAR) against
// straightforward reference implementations: the results must be the same bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <random>
#include <vector>

#include "pelorus/radar_simrad/navico.hpp"
#include "pelorus/radar_simrad/plot_extractor.hpp"

using namespace pelorus::radar_simrad;

namespace {

std::vector<uint8_t> encode_one(const std::vector<uint8_t>& levels) {
  SpokeIn in;
  in.range_m = 5655.0;
  in.samples = levels.data();
  std::vector<uint8_t> out;
  encode_spoke_frame(std::span<const SpokeIn>(&in, 1), HeaderVariant::kGen3Plus, out);
  return out;
}

// The reference CFAR mask (every cell, prefix sums), as the extractor defines it.
std::vector<uint8_t> reference_mask(const std::vector<uint8_t>& x, double cell,
                                    const ExtractorConfig& c) {
  const uint32_t n = uint32_t(x.size());
  std::vector<uint8_t> mask(n, 0);
  const uint32_t start = std::min<uint32_t>(n, uint32_t(std::ceil(c.min_range_m / cell)));
  const int G = std::max(c.cfar_guard, int(std::lround(c.cfar_guard_m / cell)));
  const int T = std::max(c.cfar_train, int(std::lround(c.cfar_train_m / cell)));
  std::vector<uint32_t> prefix(n + 1, 0);
  for (uint32_t i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + x[i];
  for (uint32_t i = start; i < n; ++i) {
    if (x[i] < c.threshold) continue;
    if (c.detector == ExtractorConfig::Detector::kThreshold) {
      mask[i] = 1;
      continue;
    }
    const int64_t lo0 = std::max<int64_t>(0, int64_t(i) - G - T),
                  lo1 = std::max<int64_t>(0, int64_t(i) - G);
    const int64_t hi0 = std::min<int64_t>(n, int64_t(i) + G + 1),
                  hi1 = std::min<int64_t>(n, int64_t(i) + G + 1 + T);
    const int64_t cnt = (lo1 - lo0) + (hi1 - hi0);
    const double noise =
        double(prefix[lo1] - prefix[lo0] + prefix[hi1] - prefix[hi0]) / double(cnt);
    if (x[i] > c.cfar_scale * noise + c.cfar_offset) mask[i] = 1;
  }
  return mask;
}

// Runs of the mask as (cells, centroid range) with the extractor's own sums, sorted.
std::vector<std::pair<uint32_t, double>> reference_runs(const std::vector<uint8_t>& x,
                                                        const std::vector<uint8_t>& mask,
                                                        double cell, uint32_t min_cells) {
  std::vector<std::pair<uint32_t, double>> out;
  for (uint32_t i = 0; i < x.size();) {
    if (!mask[i]) {
      ++i;
      continue;
    }
    double w = 0, wr = 0;
    uint32_t e = i;
    for (; e < x.size() && mask[e]; ++e) {
      const double we = double(x[e]);
      w += we, wr += we * ((e + 0.5) * cell);
    }
    if (e - i >= min_cells && w > 0) out.push_back({e - i, wr / w});
    i = e;
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST(radar_fastpath, UnpackEveryByteAtEveryPositionAndScale) {
  std::vector<uint8_t> packed(kSpokeDataLen);
  for (uint8_t scale : {uint8_t(1), uint8_t(16), uint8_t(17)}) {
    for (int shift = 0; shift < 256; shift += 37) {
      for (size_t i = 0; i < kSpokeDataLen; ++i) packed[i] = uint8_t(i * 7 + shift);
      std::vector<uint8_t> out(kSamplesPerSpoke, 0xAA);
      unpack_samples(packed.data(), out.data(), scale);
      for (size_t i = 0; i < kSpokeDataLen; ++i) {
        ASSERT_EQ(out[2 * i], uint8_t((packed[i] & 0x0F) * scale)) << "byte " << i;
        ASSERT_EQ(out[2 * i + 1], uint8_t((packed[i] >> 4) * scale)) << "byte " << i;
      }
    }
  }
}

TEST(radar_fastpath, PackClampsEveryLevelTo15) {
  std::vector<uint8_t> levels(kSamplesPerSpoke);
  for (size_t k = 0; k < levels.size(); ++k) levels[k] = uint8_t(k * 13 + k / 256);
  const auto frame = encode_one(levels);
  SpokeFrame f;
  RejectCounters rc;
  ASSERT_FALSE(decode_spoke_frame(frame, HeaderVariant::kAuto, f, rc));
  ASSERT_EQ(f.count, 1u);
  std::vector<uint8_t> out(kSamplesPerSpoke);
  unpack_samples(f.spokes[0].data, out.data(), 1);
  for (size_t k = 0; k < levels.size(); ++k)
    ASSERT_EQ(out[k], std::min<uint8_t>(levels[k], 15)) << "sample " << k;
}

// Sparse spokes take the per-candidate window sums, dense ones the prefix sum; both, and every
// detector, must give the reference detections.
TEST(radar_fastpath, DetectionsEqualTheReferenceCfar) {
  std::mt19937 rng(7);
  const double range_m = 5655.0;
  const double cell = range_m / kSamplesPerSpoke;
  for (const double dense : {0.001, 0.003, 0.6}) {
    for (const auto det :
         {ExtractorConfig::Detector::kCaCfar, ExtractorConfig::Detector::kThreshold}) {
      ExtractorConfig c;
      c.detector = det;
      c.min_cells = 1;
      c.land_margin_m = 0;
      std::vector<uint8_t> x(kSamplesPerSpoke);
      std::uniform_real_distribution<double> u(0, 1);
      for (auto& v : x) v = uint8_t(17 * (u(rng) < dense ? 8 + rng() % 8 : rng() % 4));
      // Two short extended echoes (one at the far edge, where the window is clipped) so that
      // runs are longer than one cell; few enough candidates at the low densities that the
      // window sums are taken per candidate.
      for (uint32_t k = 300; k < 306; ++k) x[k] = 255;
      for (uint32_t k = 1018; k < 1024; ++k) x[k] = 17 * 12;
      PlotExtractor ex(c, 1);
      SpokeData s;
      s.range_m = range_m;
      s.samples = x.data();
      s.count = uint32_t(x.size());
      ex.add_spoke(s);
      const auto plots = ex.finish_revolution();
      std::vector<std::pair<uint32_t, double>> got;
      for (const auto& p : plots)
        if (p.extent_range_m <= c.max_extent_range_m) got.push_back({p.cells, p.range_m});
      std::sort(got.begin(), got.end());
      auto want = reference_runs(x, reference_mask(x, cell, c), cell, c.min_cells);
      // The extractor also drops blobs longer than max_extent_range_m along the beam.
      std::erase_if(want, [&](const auto& r) { return r.first * cell > c.max_extent_range_m; });
      ASSERT_EQ(got.size(), want.size()) << "density " << dense;
      for (size_t i = 0; i < got.size(); ++i) {
        EXPECT_EQ(got[i].first, want[i].first) << "density " << dense << " run " << i;
        EXPECT_EQ(got[i].second, want[i].second) << "density " << dense << " run " << i;
      }
      EXPECT_GE(want.size(), 2u) << "the spoke should have detections to compare";
    }
  }
}
