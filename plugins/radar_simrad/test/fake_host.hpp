// The SDK's FakeHost (pelorus/sdk/testing.hpp) on the radar module, plus what the radar node
// tests need on top: every published message deep-copied with its spans (spokes, samples,
// plots) so a test can inspect a whole run afterwards, and numeric parameters set as numbers.
#pragma once

#include <cstdio>
#include <pelorus/sdk/testing.hpp>
#include <string>
#include <vector>

namespace radar_test {

struct Published {
  uint32_t port;
  std::vector<uint8_t> bytes;               // the message struct
  std::vector<std::vector<uint8_t>> spans;  // deep copies of its spans (by known schema)
};

class FakeHost : public pelorus::testing::FakeHost {
 public:
  explicit FakeHost(const std::string& plugin_id)
      : pelorus::testing::FakeHost(std::string(PELORUS_PLUGIN_DIR) + "/pelorus_radar_simrad.so",
                                   plugin_id, "test") {
    seed_value = 1234;
    on_publish = [this](uint32_t port, const void* msg) { capture(port, msg); };
  }

  using pelorus::testing::FakeHost::set;
  void set(const std::string& name, double value) {
    char b[32];
    std::snprintf(b, sizeof b, "%.17g", value);
    set(name, std::string(b));
  }

  std::vector<Published> published;

 private:
  static void copy_span(const pel_span_t& s, std::vector<std::vector<uint8_t>>& out) {
    const auto* p = static_cast<const uint8_t*>(s.data);
    out.emplace_back(p, p + size_t(s.count) * s.stride);
  }

  void capture(uint32_t port, const void* msg) {
    const uint32_t size = *static_cast<const uint32_t*>(msg);
    Published p;
    p.port = port;
    p.bytes.assign(static_cast<const uint8_t*>(msg), static_cast<const uint8_t*>(msg) + size);
    const std::string schema = descriptor()->outputs[port].schema;
    if (schema == PEL_SCHEMA_RADAR_SPOKES) {
      auto* m = static_cast<const pel_radar_spokes_t*>(msg);
      copy_span(m->spokes, p.spans);
      copy_span(m->samples, p.spans);
    } else if (schema == PEL_SCHEMA_RADAR_PLOTS) {
      copy_span(static_cast<const pel_radar_plots_t*>(msg)->plots, p.spans);
    }
    published.push_back(std::move(p));
  }
};

}  // namespace radar_test
