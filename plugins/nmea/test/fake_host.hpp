// The SDK's FakeHost (pelorus/sdk/testing.hpp) on pelorus_nmea.so, with what the NMEA node
// tests need on top: parameters and connected inputs given at construction, and everything
// the node publishes deep-copied by schema (nav states, AIS tables, tracks).
#pragma once

#include <algorithm>
#include <map>
#include <pelorus/sdk/testing.hpp>
#include <string>
#include <vector>

namespace nmea_test {

struct Published {
  std::vector<pel_nav_state_t> nav;
  std::vector<std::vector<pel_ais_target_t>> ais;
  std::vector<std::vector<pel_track_t>> tracks;
};

// The library file; each Node loads it through the SDK host.
class Library {
 public:
  explicit Library(std::string path) : path_(std::move(path)) {}
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

class Node : public pelorus::testing::FakeHost {
 public:
  Node(const Library& lib, const std::string& id, const std::map<std::string, std::string>& params,
       std::vector<int> connected_inputs = {})
      : pelorus::testing::FakeHost(lib.path(), id, "test_node") {
    for (const auto& [k, v] : params) set(k, v);
    connected = [c = std::move(connected_inputs)](uint32_t port) {
      return std::find(c.begin(), c.end(), int(port)) != c.end();
    };
    on_publish = [this](uint32_t port, const void* msg) { capture(port, msg); };
  }
  pel_status_t configure() { return create_and_configure(); }
  std::string error() const { return last_error(); }
  bool logged(const std::string& text) const {
    return std::any_of(logs.begin(), logs.end(),
                       [&](const LogLine& l) { return l.text.find(text) != std::string::npos; });
  }
  std::string last_log() const { return logs.empty() ? "" : logs.back().text; }

  Published out;

 private:
  template <class T>
  static std::vector<T> copy(const pel_span_t& s) {
    std::vector<T> v;
    for (uint32_t i = 0; i < s.count; ++i)
      v.push_back(
          *reinterpret_cast<const T*>(static_cast<const char*>(s.data) + size_t(i) * s.stride));
    return v;
  }
  void capture(uint32_t port, const void* msg) {
    const std::string schema = descriptor()->outputs[port].schema;
    if (schema == PEL_SCHEMA_NAV_STATE)
      out.nav.push_back(*static_cast<const pel_nav_state_t*>(msg));
    else if (schema == PEL_SCHEMA_AIS_TARGETS)
      out.ais.push_back(
          copy<pel_ais_target_t>(static_cast<const pel_ais_targets_t*>(msg)->targets));
    else if (schema == PEL_SCHEMA_TRACKS)
      out.tracks.push_back(copy<pel_track_t>(static_cast<const pel_tracks_t*>(msg)->tracks));
  }
};

}  // namespace nmea_test
