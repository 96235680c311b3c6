// Own-ship and AIS target state built from decoded NMEA, in the ABI's units and
// frame (SI, radians, NED of the graph origin). Kept apart from the node so it
// can be tested without a host.
#pragma once

#include <pelorus/abi/msg/ais.h>
#include <pelorus/abi/msg/nav_state.h>

#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "pelorus/marine/angles.hpp"
#include "pelorus/nmea/ais.hpp"
#include "pelorus/nmea/geo.hpp"
#include "pelorus/nmea/nav.hpp"

namespace pelorus::nmea_plugin {

constexpr double kKnot = 1852.0 / 3600.0;  // m/s per knot
using marine::kPi;
// NavState angles are in [-pi, pi): the one wrap of the tree (libs/marine/angles.hpp).
inline double wrap_pi(double a) {
  return marine::wrap_to_pi(a);
}

struct NavOptions {
  bool use_magnetic_heading = false;  // HDG/HDM only if no true heading source
  double magnetic_variation_deg = 0;  // used when neither HDG nor RMC gives one
  double max_age_s = 5.0;             // older components lose their valid bit
};

class OwnShip {
 public:
  OwnShip(nmea::LocalFrame frame, NavOptions opts) : frame_(frame), opts_(opts) {}

  // Returns true if the sentence changed the state.
  bool update(const nmea::NavSentence& s, int64_t now_ns);
  // The current NavState (valid bits from what is known and fresh).
  pel_nav_state_t state(int64_t now_ns) const;
  bool has_anything() const { return pos_ns_ || heading_ns_ || vel_ns_; }

 private:
  bool fresh(const std::optional<int64_t>& t, int64_t now) const {
    return t && static_cast<double>(now - *t) * 1e-9 <= opts_.max_age_s;
  }
  nmea::LocalFrame frame_;
  NavOptions opts_;
  double lat_ = 0, lon_ = 0;
  double heading_deg_ = 0, cog_deg_ = 0, sog_kn_ = 0, rot_dpm_ = 0;
  std::optional<double> variation_deg_;
  std::optional<int64_t> pos_ns_, heading_ns_, vel_ns_, rot_ns_, true_heading_ns_;
};

struct AisOptions {
  double max_age_s = 360.0;  // targets without a position report this long are dropped
  // With a wall clock (now_ns = ns since the epoch), date the position by the
  // UTC second the transponder puts in the message (field "second", 0-59)
  // instead of by its arrival: removes the slot/relay latency from the
  // prediction. Off for simulated clocks, where now_ns is not UTC.
  bool fix_time_from_second = false;
};

class AisTable {
 public:
  AisTable(nmea::LocalFrame frame, AisOptions opts) : frame_(frame), opts_(opts) {}
  // Returns true if a position-bearing message updated a target.
  bool update(const nmea::Json& message, int64_t now_ns);
  // Drops stale targets; returns the targets with a position, ordered by MMSI.
  std::vector<pel_ais_target_t> snapshot(int64_t now_ns);
  size_t size() const { return targets_.size(); }

 private:
  struct Entry {
    pel_ais_target_t t{};
    bool has_position = false;
  };
  nmea::LocalFrame frame_;
  AisOptions opts_;
  std::map<uint32_t, Entry> targets_;  // ordered: deterministic output
};

}  // namespace pelorus::nmea_plugin
