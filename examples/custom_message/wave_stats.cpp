// Subscriber of the custom message com.example.msg.SeaState (built as a library
// of its own, sharing only sea_state.h with the publisher): keeps a running
// summary and publishes it as another custom type, com.example.msg.SeaStateStats.
#include <algorithm>
#include <pelorus/sdk/plugin.hpp>

#include "sea_state.h"

namespace {

class WaveStats : public pelorus::Node {
 public:
  static pelorus::PluginSpec spec() {
    return pelorus::PluginSpec("com.example.wave_stats", PEL_KIND_OTHER)
        .name("Sea-state summary")
        .vendor("Example Marine Ltd")
        .version("1.0.0")
        .description("running maximum and mean of the buoy's reports")
        .input<example_sea_state_t>("sea_state", PEL_PORT_REQUIRED, "reports")
        .output<example_sea_state_stats_t>("stats", "one summary per report");
  }
  using Node::Node;
  void on_input(uint32_t, const void* message) override {
    // Copied out: a producer of an older minor may have sent a shorter struct.
    example_sea_state_t m{};
    std::memcpy(&m, message,
                std::min<size_t>(sizeof m, static_cast<const pel_header_t*>(message)->struct_size));
    ++reports_;
    if (m.sequence != last_ + 1) ++out_of_order_;
    last_ = m.sequence;
    max_height_ = std::max(max_height_, m.significant_height_m);
    period_sum_ += m.peak_period_s;
    double energy = 0;
    const pelorus::Span<example_spectrum_bin_t> bins(m.spectrum);
    for (uint32_t i = 0; i < bins.size(); ++i) {
      // Bin width from the neighbours' centres (the first bin's from the second).
      double lo = i ? bins[i - 1].frequency_hz : 0.0;
      energy += bins[i].density_m2s * (bins[i].frequency_hz - lo);
    }
    auto s = pelorus::make_message<example_sea_state_stats_t>(m.header.stamp_ns);
    s.reports = reports_;
    s.out_of_order = out_of_order_;
    s.max_height_m = max_height_;
    s.mean_period_s = period_sum_ / reports_;
    s.last_energy_m2 = energy;
    publish(0, s);
  }

 private:
  uint32_t reports_ = 0, out_of_order_ = 0, last_ = 0;
  double max_height_ = 0, period_sum_ = 0;
};

}  // namespace

PEL_REGISTER_NODE(WaveStats);
PEL_PLUGIN_LIBRARY();
