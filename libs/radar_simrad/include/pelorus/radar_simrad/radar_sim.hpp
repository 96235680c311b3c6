// Radar simulation: a spoke-level model of a Navico 4G and a fast plot-level radar model.
//
// SpokeSimulator renders what the antenna would see, spoke by spoke, in real 4G geometry (2048
// spokes per revolution, 1024 4-bit samples, default 2.8 s per revolution as in the paper's Table
// II): other vessels as extended targets (a grid of scatterers over their length x width,
// two-way Gaussian beam pattern of fixed angular width, so the footprint grows with range, and a
// range response whose pulse length grows with the range setting), land polygons, sea clutter
// (K-distributed: gamma texture x exponential speckle, Rayleigh amplitude when the texture is
// constant) whose strength grows with sea state and decays with range, receiver noise, a per-scan
// detection draw with probability P_D, and the own ship's motion and turn during the revolution.
// Powers are log-compressed to 4-bit levels like the radar's video. The output is SpokeIn lines
// ready for encode_spoke_frame().
//
// PlotSimulator skips the video entirely: once per scan it turns ground truth into plots with
// P_D, polar noise (sigma_r, sigma_theta), Poisson clutter uniform over the covered annulus and a
// range limit. Fast evaluations use it.
//
// Both are deterministic functions of their seed and inputs (own xoshiro256** generator, own
// normal/gamma samplers: results do not depend on the standard library's distributions).
//
// Both also carry the robustness knobs of the paper's experiments, off by default: track loss
// (a target's returns vanish for a time window), false echoes (spurious earth-fixed point
// echoes that persist for a few scans, so a tracker can form false tracks from them) and, for
// the plot model, a scale on the measurement noise (the reported sigma stays the nominal one, as
// a tracker tuned for the paper's radar would assume). The knobs draw from their own generator,
// so switching them on leaves every other random draw of a run unchanged.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <numbers>
#include <span>
#include <string>
#include <vector>

#include "pelorus/radar_simrad/geometry.hpp"
#include "pelorus/radar_simrad/halo.hpp"
#include "pelorus/radar_simrad/navico.hpp"
#include "pelorus/radar_simrad/plot_extractor.hpp"

namespace pelorus::radar_simrad {

class Rng {
 public:
  explicit Rng(uint64_t seed = 1);
  // Inline: the spoke simulator draws ~1000 numbers per spoke.
  uint64_t next() { return next(s_); }
  double uniform() { return double(next() >> 11) * 0x1.0p-53; }              // [0,1)
  double uniform_pos() { return (double(next() >> 11) + 0.5) * 0x1.0p-53; }  // (0,1)
  double normal();
  double exponential() { return -std::log(uniform_pos()); }
  double gamma(double shape);  // mean = shape (scale 1)
  uint32_t poisson(double mean);
  // Raw state, for hot loops that keep the generator in registers (same sequence as next()).
  const std::array<uint64_t, 4>& state() const { return s_; }
  void set_state(const std::array<uint64_t, 4>& s) { s_ = s; }
  static uint64_t next(std::array<uint64_t, 4>& s) {
    const uint64_t r = rotl(s[1] * 5, 7) * 9;
    const uint64_t t = s[1] << 17;
    s[2] ^= s[0], s[3] ^= s[1], s[1] ^= s[2], s[0] ^= s[3];
    s[2] ^= t;
    s[3] = rotl(s[3], 45);
    return r;
  }

 private:
  static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::array<uint64_t, 4> s_;
  bool have_spare_ = false;
  double spare_ = 0;
};

// Track loss: no returns of target `target_id` (a GroundTruth vessel id; 0 = every target) for
// simulated times in [start_ns, end_ns).
struct TrackLoss {
  uint32_t target_id = 0;
  int64_t start_ns = 0, end_ns = 0;
  bool covers(uint32_t id, int64_t t_ns) const {
    return (target_id == 0 || target_id == id) && t_ns >= start_ns && t_ns < end_ns;
  }
};
bool any_loss(std::span<const TrackLoss> losses, uint32_t id, int64_t t_ns);
// "ID:START_S:DURATION_S[,ID:START_S:DURATION_S...]" (seconds of simulated time; "" = none).
// Throws std::invalid_argument naming the bad entry.
std::vector<TrackLoss> parse_track_loss(const std::string& text);

// Spurious echoes: at every scan a Poisson number (mean `per_scan`) of new earth-fixed points,
// uniform in area over the annulus [min_range_m, max_range_m] around the own ship (max 0 = the
// radar's range), each lasting `scans` scans.
struct FalseEchoConfig {
  double per_scan = 0;
  uint32_t scans = 1;
  double min_range_m = 200;
  double max_range_m = 0;
};

class FalseEchoes {
 public:
  struct Echo {
    double north_m, east_m;
    uint64_t last_scan;
  };
  FalseEchoes(FalseEchoConfig cfg, uint64_t seed);
  // Ages out expired echoes and draws the new ones of scan `scan` (call once per scan).
  void new_scan(uint64_t scan, const Pose& own, double radar_range_m);
  const std::vector<Echo>& echoes() const { return echoes_; }
  const FalseEchoConfig& config() const { return cfg_; }

 private:
  FalseEchoConfig cfg_;
  Rng rng_;
  std::vector<Echo> echoes_;
};

// A target's state at `stamp_ns`, propagated at constant velocity to each spoke's time.
struct SimTarget {
  uint32_t id = 0;
  double north_m = 0, east_m = 0, heading_rad = 0;
  double v_north_mps = 0, v_east_mps = 0;
  double length_m = 10, width_m = 4;
};

// Own-ship (antenna) motion: pose at stamp_ns plus NED velocity and yaw rate.
struct OwnMotion {
  int64_t stamp_ns = 0;
  Pose pose;
  double v_north_mps = 0, v_east_mps = 0, yaw_rate_radps = 0;
  Pose at(int64_t t_ns) const;
};

struct SpokeSimConfig {
  double range_m = 22224;  // 12 NM; encoded to the nearest 4G range code
  double period_s = 2.8;
  uint32_t spokes_per_rev = kSpokesPerRev;
  uint32_t samples = kSamplesPerSpoke;
  double beamwidth_rad = 5.2 * std::numbers::pi / 180.0;  // 4G horizontal -3 dB width
  double pulse_min_m = 7.5;         // range response length at short range settings
  double pulse_per_range = 0.0025;  // ... grows with the range setting
  double pulse_max_m = 120;
  double p_d = 0.95;  // per target and revolution
  // Per target and revolution Gaussian offsets of the whole echo (heading-sensor error, glint,
  // roll): 0 renders the geometry exactly; 20 m / 2.3 deg reproduces the paper's plot noise.
  double range_jitter_m = 0.0;
  double bearing_jitter_rad = 0.0;
  double sea_state = 2;       // Douglas 0..9
  bool k_distributed = true;  // false: Rayleigh clutter (constant texture)
  // The radar's automatic sea-clutter control: receiver gain at each range is reduced (like STC)
  // so that the mean clutter-to-noise is at most auto_sea_residual_db per unit of sea state;
  // spikes above the mean remain, and near targets are attenuated as on a real set.
  bool auto_sea = true;
  double auto_sea_residual_db = 2.0;
  // Mean clutter-to-noise at 500 m: clutter_ref_db + clutter_db_per_state * sea_state; it falls
  // as r^-3 outside 500 m and is flat inside 200 m.
  double clutter_ref_db = -4.0;
  double clutter_db_per_state = 7.0;
  double target_snr_db_1km = 75.0;  // for 20 m^2 at 1 km
  double land_snr_db_1km = 60.0;
  double db_per_level = 2.5;  // 4-bit log video: level = (10 log10(P/N) - offset) / step
  double level_offset_db = 3.0;
  bool send_heading = true;  // fill the spoke heading field (true heading)
  std::vector<Polygon> land;
  // Receiver noise of the cells without any signal or clutter (most of a spoke beyond the
  // clutter range) is copied from a table of this many i.i.d. noise levels, drawn once from the
  // exact level distribution, at a random offset per spoke: the same marginal distribution and
  // cell-to-cell independence within a spoke at the cost of a memcpy. Two spokes share noise
  // only if they draw the same offset (probability 1/size per pair). Cells with clutter or a
  // target echo use the table's speckle draw of that cell for their exponential speckle too
  // (the clutter texture is still drawn per 8-cell patch and spoke).
  // 0 = one draw per cell from the main generator.
  uint32_t noise_table_size = 1u << 20;
  std::vector<TrackLoss> track_loss;
  FalseEchoConfig false_echoes;  // rendered as point echoes of false_echo_rcs_m2
  double false_echo_rcs_m2 = 20;
  // HALO Doppler marks (kOff: plain 4G video, unchanged). A target whose radial speed over
  // ground exceeds doppler_speed_mps marks the cells where its echo is most of the power and
  // the level reaches doppler_min_level: 15 closing, 14 opening (kBoth only). Other video is
  // capped at 13, as on a HALO with Doppler on; the main bang is 13.
  DopplerMode doppler = DopplerMode::kOff;
  double doppler_speed_mps = 0.5;
  uint8_t doppler_min_level = 4;
  uint64_t seed = 1;
};

class SpokeSimulator {
 public:
  explicit SpokeSimulator(SpokeSimConfig cfg);
  const SpokeSimConfig& config() const { return cfg_; }
  double encoded_range_m() const { return range_m_; }  // what the spoke header will say
  void set_own(const OwnMotion& own) { own_ = own; }
  void set_targets(int64_t stamp_ns, std::vector<SimTarget> targets);
  // The first spoke of revolution 0 is at `t0_ns`.
  void start(int64_t t0_ns);
  // Renders all spokes with time <= t_ns in frames of up to `frame_spokes`. For each frame the
  // callback gets the lines and the time of every line.
  using FrameFn = std::function<void(std::span<const SpokeIn>, std::span<const int64_t>)>;
  void render_until(int64_t t_ns, const FrameFn& fn, uint32_t frame_spokes = 32);
  uint64_t spokes_rendered() const { return next_spoke_; }
  int64_t spoke_time(uint64_t k) const;
  // Renders one spoke (samples 0..15) at antenna angle index `idx` and time t; exposed for tests.
  void render_spoke(uint32_t idx, int64_t t_ns, uint8_t* out);

 private:
  SpokeSimConfig cfg_;
  double range_m_;
  double pulse_m_;
  Rng rng_;
  OwnMotion own_;
  int64_t targets_ns_ = 0;
  std::vector<SimTarget> targets_;
  std::vector<uint8_t> visible_;  // per target, drawn once per revolution
  std::vector<double> jitter_r_, jitter_b_;
  int64_t t0_ = 0;
  bool started_ = false;
  uint64_t next_spoke_ = 0;
  uint64_t rev_ = UINT64_MAX;
  std::vector<float> power_;
  std::vector<float> power_app_, power_rec_;  // Doppler: power of closing / opening targets
  std::vector<uint8_t> lines_;
  std::vector<double> crossings_;
  std::array<double, 16> noise_cdf_{};  // P(noise level <= k)
  std::array<uint64_t, 16> noise_u53_{};
  std::array<double, 16> level_min_p_{};             // smallest power (/noise) of each video level
  std::vector<uint8_t> noise_table_;                 // noise_table_size + samples levels, or empty
  std::vector<float> speckle_table_;                 // the speckle draw behind each of those levels
  std::vector<double> clutter_mean_, clutter_gain_;  // per cell
  FalseEchoes false_;
};

struct PlotSimConfig {
  double p_d = 0.9;
  double sigma_range_m = 20;
  double sigma_bearing_rad = 2.3 * std::numbers::pi / 180.0;
  double cov_floor_m2 = 0;
  double min_range_m = 50;
  double max_range_m = 22224;
  double clutter_per_km2 = 0.01;  // mean false plots per km^2 per scan
  // True measurement noise = noise_scale x sigma; plots still report sigma.
  double noise_scale = 1.0;
  std::vector<TrackLoss> track_loss;
  FalseEchoConfig false_echoes;  // measured with the same (scaled) noise as targets
  uint64_t seed = 1;
};

class PlotSimulator {
 public:
  explicit PlotSimulator(PlotSimConfig cfg);
  const PlotSimConfig& config() const { return cfg_; }
  // One scan at `stamp_ns` seen from `own`; targets must already be at stamp_ns.
  std::vector<Plot> scan(int64_t stamp_ns, const Pose& own, std::span<const SimTarget> targets);

 private:
  Plot make_plot(int64_t t, const Pose& own, double r, double b) const;
  PlotSimConfig cfg_;
  Rng rng_;
  FalseEchoes false_;
  Rng false_noise_;
  uint64_t scan_ = 0;
};

}  // namespace pelorus::radar_simrad
