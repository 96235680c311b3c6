// The relay again, compiled by clang++ against libc++ (see CMakeLists.txt):
// it shares no C++ runtime with the g++/libstdc++ host, only the C ABI.
#include <pelorus/sdk/plugin.hpp>
#include <string>

namespace {
class CxxRelay : public pelorus::Node {
 public:
  static pelorus::PluginSpec spec() {
    return pelorus::PluginSpec("org.pelorus.testcxx.relay", PEL_KIND_OTHER)
        .input<pel_nav_state_t>("in", PEL_PORT_REQUIRED)
        .output<pel_nav_state_t>("out")
        .param_double("add", 1.0, -1e9, 1e9, "m", "added to north_m");
  }
  using Node::Node;
  void configure() override {
    add_ = param_double("add");
    log_info("libc++ relay adds " + std::to_string(add_));
  }
  void on_input(uint32_t, const void* msg) override {
    last_ = *static_cast<const pel_nav_state_t*>(msg);
  }
  void step(int64_t now) override {
    auto m = last_;
    m.header.stamp_ns = now;
    m.north_m += add_;
    publish(0, m);
  }

 private:
  pel_nav_state_t last_{};
  double add_ = 1;
};
}  // namespace
PEL_REGISTER_NODE(CxxRelay);
PEL_PLUGIN_LIBRARY();
