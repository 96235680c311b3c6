// Publisher of the custom message com.example.msg.SeaState: a simulated wave
// buoy whose report k (from 1) has H_s = 1 + 0.25 k m, T_p = 8 + 0.5 k s,
// direction 0.1 k rad, and a three-bin spectrum with density k (i + 1) m^2/Hz at
// 0.05 (i + 1) Hz, so that whoever reads a recording can check every value.
#include <pelorus/sdk/plugin.hpp>
#include <vector>

#include "sea_state.h"

namespace {

class WaveBuoy : public pelorus::Node {
 public:
  static pelorus::PluginSpec spec() {
    return pelorus::PluginSpec("com.example.wave_buoy", PEL_KIND_HARDWARE_DRIVER)
        .name("Wave buoy (simulated)")
        .vendor("Example Marine Ltd")
        .version("1.0.0")
        .description("publishes a com.example.msg.SeaState report per step")
        .output<example_sea_state_t>("sea_state", "the buoy's reports")
        .param_string("station", "buoy-A", "station name in the reports")
        .param_double("north_m", 100.0, -1e7, 1e7, "m", "buoy position, NED north")
        .param_double("east_m", -50.0, -1e7, 1e7, "m", "buoy position, NED east");
  }
  using Node::Node;
  void configure() override {
    station_ = param_string("station");
    if (station_.size() >= sizeof(example_sea_state_t{}.station))
      throw pelorus::ConfigError("station: at most 19 bytes");
    north_ = param_double("north_m");
    east_ = param_double("east_m");
  }
  void step(int64_t now_ns) override {
    const double k = ++sequence_;
    std::vector<example_spectrum_bin_t> bins(3);
    for (size_t i = 0; i < bins.size(); ++i) bins[i] = {0.05 * double(i + 1), k * double(i + 1)};
    auto m = pelorus::make_message<example_sea_state_t>(now_ns);
    m.sequence = sequence_;
    m.quality = 0.5f;
    m.significant_height_m = 1.0 + 0.25 * k;
    m.peak_period_s = 8.0 + 0.5 * k;
    m.direction_rad = 0.1 * k;
    m.position_ne[0] = north_;
    m.position_ne[1] = east_;
    m.station_id = 7;
    std::snprintf(m.station, sizeof m.station, "%s", station_.c_str());
    m.spectrum = pelorus::make_span(bins);
    publish(0, m);
  }

 private:
  std::string station_;
  double north_ = 0, east_ = 0;
  uint32_t sequence_ = 0;
};

}  // namespace

PEL_REGISTER_NODE(WaveBuoy);
PEL_PLUGIN_LIBRARY();
