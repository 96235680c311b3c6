// org.pelorus.nmea.ais_fusion — radar tracks + AIS -> tracks with AIS length
// and AIS-only targets (see fusion.hpp for the association rules).
#include <pelorus/sdk/plugin.hpp>

#include "fusion.hpp"

namespace pelorus::nmea_plugin {

class AisFusion : public Node {
 public:
  static PluginSpec spec() {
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
        .input<pel_tracks_t>("tracks", 0, "radar tracker output (optional: AIS-only without it)")
        .input<pel_ais_targets_t>("ais", PEL_PORT_REQUIRED, "AIS target table")
        .output<pel_tracks_t>("tracks", "radar tracks with length_m + AIS-only tracks")
        .param_double("gate_chi2", 13.8, 0.1, 1000, "",
                      "position gate on the Mahalanobis distance^2 (2 dof)")
        .param_double("ais_sigma_m", 10.0, 0.1, 1000, "m", "AIS position standard deviation")
        .param_double("velocity_gate_mps", 3.0, 0.01, 100, "m/s", "max velocity difference")
        .param_double("max_ais_age_s", 60.0, 0.1, 3600, "s", "ignore older AIS reports")
        .param_double("max_prediction_s", 30.0, 0.0, 3600, "s", "cap of the latency prediction")
        .param_double("ais_velocity_sigma_mps", 0.5, 0.01, 100, "m/s",
                      "velocity sigma of AIS-only tracks")
        .param_bool("add_ais_only", true,
                    "publish unassociated AIS targets as tracks (without a tracks input, give the "
                    "node a rate_hz and it publishes AIS-only tracks at that rate)");
  }
  using Node::Node;

  void configure() override {
    p_.gate_chi2 = param_double("gate_chi2");
    p_.ais_sigma_m = param_double("ais_sigma_m");
    p_.velocity_gate_mps = param_double("velocity_gate_mps");
    p_.max_ais_age_s = param_double("max_ais_age_s");
    p_.max_prediction_s = param_double("max_prediction_s");
    p_.ais_velocity_sigma_mps = param_double("ais_velocity_sigma_mps");
    p_.add_ais_only = param_bool("add_ais_only");
  }

  void on_input(uint32_t port, const void* msg) override {
    if (port == 1) {
      ais_ =
          Span<pel_ais_target_t>(static_cast<const pel_ais_targets_t*>(msg)->targets).to_vector();
      return;
    }
    const auto& in = *static_cast<const pel_tracks_t*>(msg);
    emit(Span<pel_track_t>(in.tracks).to_vector(), in.header.stamp_ns, in.scan);
  }

  // Only used when no tracker is connected: AIS alone as the obstacle source.
  void step(int64_t now_ns) override {
    if (input_connected(0)) return;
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
    publish(0, m);
  }

  FusionParams p_;
  std::vector<pel_ais_target_t> ais_;
  std::map<uint32_t, int64_t> first_seen_;
  std::map<uint64_t, pel_track_t> last_ais_;
  uint32_t scan_ = 0;
};

PEL_REGISTER_NODE(AisFusion);

}  // namespace pelorus::nmea_plugin
