// Reading a run's recording back for evaluation.
//
// The host owns the MCAP format and the message schemas, so the recording is
// decoded by `pelorus export REC --topic T --format jsonl` (field names are
// the C struct field names) and the JSON lines are parsed here into the time
// series the metrics and the report need. The per-line parsers are separate
// from the process handling so they can be tested on literal lines. Times are
// the messages' header stamps (simulated time) in seconds.
#pragma once

#include <string>
#include <vector>

#include "pelorus/eval/json.hpp"
#include "pelorus/eval/metrics.hpp"

namespace pelorus::eval {

/// Topic names: "/<node>/<port>" of the default graph (configs/default.yaml).
struct Topics {
  std::string truth = "/sim/truth";
  std::string colav = "/colav/colav";
  std::string guidance = "/guidance/guidance";
  std::string diagnostics = "/colav/diagnostics";
  std::string tracks = "/tracker/tracks";
};

/// The SB-MPC's cost of each candidate behaviour at one decision.
struct DiagFrame {
  double t_s = 0;
  int chosen = -1;
  std::vector<double> course_offset_rad, speed_factor, total;
};

struct RunRecording {
  std::vector<VesselInfo> vessels;  // by first appearance
  std::vector<TruthFrame> frames;
  std::vector<ColavSample> colav;
  std::vector<GuidanceSample> guidance;
  std::vector<DiagFrame> diagnostics;
  std::vector<TrackPoint> tracks;
  // Track messages read, empty ones included: a run whose tracker never confirmed anything
  // (a clutter-only run) has tracking figures (0 false tracks), not none.
  size_t track_messages = 0;
  std::vector<std::string> missing_topics;  // optional topics not in the recording
  // The scenario's land polygons (not from the recording: the suite adds them from the
  // scenario file), drawn under the trajectories.
  std::vector<LandPolygon> land;
};

/// Per-line parsers (one `export --format jsonl` line each). They throw
/// std::runtime_error naming the missing field.
void add_truth_line(const Json& j, RunRecording& r);
void add_colav_line(const Json& j, RunRecording& r);
void add_guidance_line(const Json& j, RunRecording& r);
void add_diagnostics_line(const Json& j, RunRecording& r);
void add_tracks_line(const Json& j, RunRecording& r);

/// Decodes `recording` with `<exe> export`. The truth topic is required; the
/// others are optional (listed in missing_topics when absent). `log_path`
/// collects export's stderr. Throws std::runtime_error on failure.
RunRecording load_recording(const std::string& exe, const std::string& recording,
                            const Topics& topics, const std::string& log_path);

}  // namespace pelorus::eval
