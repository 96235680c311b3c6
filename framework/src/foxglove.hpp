// Foxglove views of a run: the Pelorus messages of a recording (or of a live run,
// `record_views: true`) turned into JSON channels with the JSON Schemas of
// @foxglove/schemas, so that Foxglove's 3D, Map, Plot and Log panels show a run
// without custom code. `pelorus export RECORDING --to foxglove OUT.mcap` writes
// them into a new MCAP; the runtime writes them beside the pelorus-c channels.
//
// Frames: "world" is Foxglove's z-up display frame (x east, y north, z up);
// "ned" is the graph origin's NED frame (x north, y east, z down), a fixed
// rotation of "world"; "own_ship" is the body frame (x forward, y starboard,
// z down) at the own ship's NED position and heading. Every NED position of the
// Pelorus messages is drawn in "ned" as it is, so no coordinate is converted.
// WGS-84 (foxglove.LocationFix) comes from NavState's latitude/longitude when
// the navigation source sets them, or from a given origin.
//
// Channels (topics are a contract; docs/foxglove/ layouts refer to them):
//   /foxglove/tf             foxglove.FrameTransform  world->ned, ned->own_ship
//   /foxglove/own_ship       foxglove.SceneUpdate     own ship hull (frame own_ship)
//   /foxglove/vessels        foxglove.SceneUpdate     other vessels' truth (simulation)
//   /foxglove/tracks         foxglove.SceneUpdate     tracks: 2-sigma ellipse, velocity, id
//   /foxglove/obstacles      foxglove.SceneUpdate     obstacles: d_safe + L/2 circle, id
//   /foxglove/path           foxglove.SceneUpdate     SB-MPC's chosen behaviour, predicted
//   /foxglove/fix/own_ship   foxglove.LocationFix     own ship in WGS-84
//   /foxglove/fix/targets    foxglove.LocationFix     each track (or true vessel) in WGS-84
//   /foxglove/radar          foxglove.RawImage        PPI of each radar revolution (mono8)
//   /foxglove/log            foxglove.Log             run events (decisions, tracks, links)
//   /foxglove/decision       pelorus.views.Decision   decision and cost time series (JSON)
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mcap.hpp"

namespace spdlog {
class logger;
}

namespace pelorus::host {

struct FoxgloveViewOptions {
  double d_safe_m = 185.2;  // SB-MPC's default d_safe; the run's value if its config sets it
  double horizon_s = 300;   // SB-MPC's default prediction horizon T
  bool has_origin = false;  // WGS-84 of the graph origin, radians (else from NavState)
  double origin_lat_rad = 0, origin_lon_rad = 0;
  uint32_t radar_image_px = 512;  // side of the PPI image
};

/// d_safe_m and horizon_s of the first SB-MPC node of a resolved config (the
/// recording's pelorus.run metadata), where the config sets them.
FoxgloveViewOptions view_options_from_config(const std::string& resolved_yaml);

class FoxgloveServer;

class FoxgloveViews {
 public:
  FoxgloveViews(McapWriter& writer, FoxgloveViewOptions options);
  /// Into a recording, to live clients of a Foxglove WebSocket server, or both.
  FoxgloveViews(McapWriter* writer, FoxgloveServer* server, FoxgloveViewOptions options);
  ~FoxgloveViews();
  FoxgloveViews(const FoxgloveViews&) = delete;
  FoxgloveViews& operator=(const FoxgloveViews&) = delete;

  /// Writes the schemas and channels (before any message).
  void add_channels();
  /// One Pelorus message (a valid struct with its spans) published on `source`
  /// (any id unique per topic) with schema `schema` (without version). The
  /// first source of each schema feeds the views; others are counted, not drawn.
  void on_message(uint32_t source, const std::string& schema, const void* msg, uint64_t log_time);
  /// Copies what these loggers log (info and above) to /foxglove/log until finish().
  void attach_log(const std::vector<std::shared_ptr<spdlog::logger>>& loggers);
  /// A host event for the log panel (level: 1 debug .. 5 fatal, as foxglove.Log).
  void log(uint64_t log_time, int level, const std::string& name, const std::string& message);
  /// Detaches from the loggers and writes what is still pending (log lines, the
  /// radar picture of the last revolution). Call before the writer closes.
  void finish();
  uint64_t messages() const;
  /// Sources left out because an earlier source of the same schema feeds the views.
  const std::map<uint32_t, std::string>& ignored_sources() const;

 private:
  struct State;
  std::unique_ptr<State> s_;
};

/// `pelorus export RECORDING --to foxglove OUT.mcap`: returns the exit code and
/// prints errors (naming the file) on stderr.
int export_foxglove(const std::string& in, const std::string& out, bool recover,
                    const std::optional<std::pair<double, double>>& origin_deg,
                    McapCompression compression);

}  // namespace pelorus::host
