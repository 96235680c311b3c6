// org.pelorus.nmea.ais_fusion — radar tracks + AIS -> tracks with AIS length
// and AIS-only targets (see fusion.hpp for the association rules).
#include <pelorus/sdk/plugin.hpp>

#include "fusion.hpp"

namespace pelorus::nmea_plugin {

class AisFusion : public Node {
 public:
  static constexpr Input<pel_tracks_t> radar{
      "tracks", 0, "radar tracker output (optional: AIS-only without it)"};
  static constexpr Input<pel_ais_targets_t> ais{"ais", PEL_PORT_REQUIRED, "AIS target table"};
  static constexpr Output<pel_tracks_t> fused{"tracks",
                                              "radar tracks with length_m + AIS-only tracks"};
  static PluginSpec spec() {
    using P = FusionParams;
    return PluginSpec("org.pelorus.nmea.ais_fusion", PEL_KIND_SENSOR_PROCESSING)
        .name("AIS / radar track fusion")
        .vendor("Pelorus")
        .version("0.1.0")
        .description(
            "On each Tracks message: predicts the latest AIS reports to the tracks' time, "
            "associates them with radar tracks (chi-square position gate + velocity gate, greedy "
            "nearest first), fills length_m from AIS dimensions and appends unassociated AIS "
            "targets as confirmed tracks (id 0x4149530000000000 + MMSI). Output feeds the "
            "obstacle manager like any tracker.")
        .input(radar, &AisFusion::on_radar)
        .input(ais, &AisFusion::on_ais)
        .output(fused)
        .param("gate_chi2", &P::gate_chi2, 0.1, 1000, "",
               "position gate on the Mahalanobis distance^2 (2 dof)")
        .param("ais_sigma_m", &P::ais_sigma_m, 0.1, 1000, "m", "AIS position standard deviation")
        .param("velocity_gate_mps", &P::velocity_gate_mps, 0.01, 100, "m/s",
               "max velocity difference")
        .param("max_ais_age_s", &P::max_ais_age_s, 0.1, 3600, "s", "ignore older AIS reports")
        .param("max_prediction_s", &P::max_prediction_s, 0.0, 3600, "s",
               "cap of the latency prediction")
        .param("ais_velocity_sigma_mps", &P::ais_velocity_sigma_mps, 0.01, 100, "m/s",
               "velocity sigma of AIS-only tracks")
        .param("add_ais_only", &P::add_ais_only,
               "publish unassociated AIS targets as tracks (without a tracks input, give the "
               "node a rate_hz and it publishes AIS-only tracks at that rate)");
  }
  using Node::Node;

  void configure() override { p_ = params<FusionParams>(); }

  void on_ais(const pel_ais_targets_t& m) { ais_ = Span<pel_ais_target_t>(m.targets).to_vector(); }
  void on_radar(const pel_tracks_t& in) {
    emit(Span<pel_track_t>(in.tracks).to_vector(), in.header.stamp_ns, in.scan);
  }

  // Only used when no tracker is connected: AIS alone as the obstacle source.
  void step(int64_t now_ns) override {
    if (input_connected(radar)) return;
    emit({}, now_ns, scan_++);
  }

 private:
  void emit(const std::vector<pel_track_t>& radar, int64_t stamp, uint32_t scan) {
    FusionResult r = fuse(radar, ais_, stamp, p_, first_seen_);
    auto m = make_message<pel_tracks_t>(stamp);
    m.scan = scan;
    // AIS-only tracks that vanish (stale, or now matched to a radar track) end
    // with one TERMINATED report, as the Tracks contract requires.
    std::map<uint64_t, pel_track_t> now_ais;
    for (const auto& t : r.tracks) {
      if (t.id >= kAisTrackIdBase) now_ais[t.id] = t;
    }
    for (auto& [id, t] : last_ais_) {
      if (now_ais.count(id)) continue;
      pel_track_t end = t;
      end.status = PEL_TRACK_TERMINATED;
      r.tracks.push_back(end);
    }
    last_ais_ = std::move(now_ais);
    m.tracks = make_span(r.tracks);
    publish(fused, m);
  }

  FusionParams p_;
  std::vector<pel_ais_target_t> ais_;
  std::map<uint32_t, int64_t> first_seen_;
  std::map<uint64_t, pel_track_t> last_ais_;
  uint32_t scan_ = 0;
};

PEL_REGISTER_NODE(AisFusion);

}  // namespace pelorus::nmea_plugin
