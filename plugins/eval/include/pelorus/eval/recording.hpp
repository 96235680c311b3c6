// Reading a run's recording back for evaluation.
//
// The recording is read with the SDK's typed reader (pelorus/sdk/recording.hpp):
// one pass over the MCAP file, each message decoded into its C struct by the
// host's own code. Channels are chosen by schema (the one channel carrying
// pelorus.msg.GroundTruth, ColavCommand, GuidanceReference, ColavDiagnostics,
// Tracks), whatever the graph named its nodes; a topic in Topics overrides that
// where a graph records several. The per-message converters are separate from
// the file handling so they can be tested on literal structs. Times are the
// messages' header stamps (simulated time) in seconds.
#pragma once

#include <pelorus/abi/messages.h>

#include <string>
#include <vector>

#include "pelorus/eval/metrics.hpp"

namespace pelorus::eval {

/// Topics to read ("/<node>/<port>"); empty: the one channel carrying the schema.
struct Topics {
  std::string truth;        // pelorus.msg.GroundTruth
  std::string colav;        // pelorus.msg.ColavCommand
  std::string guidance;     // pelorus.msg.GuidanceReference
  std::string diagnostics;  // pelorus.msg.ColavDiagnostics
  std::string tracks;       // pelorus.msg.Tracks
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
  // Optional channels without messages: the topic asked for, else the schema name.
  std::vector<std::string> missing_topics;
  // The scenario's land polygons (not from the recording: the suite adds them from the
  // scenario file), drawn under the trajectories.
  std::vector<LandPolygon> land;
};

/// Per-message converters. Non-finite values of required figures are kept as NaN.
void add_truth(const pel_ground_truth_t& m, RunRecording& r);
void add_colav(const pel_colav_command_t& m, RunRecording& r);
void add_guidance(const pel_guidance_reference_t& m, RunRecording& r);
void add_diagnostics(const pel_colav_diagnostics_t& m, RunRecording& r);
void add_tracks(const pel_tracks_t& m, RunRecording& r);

/// Reads `recording`. Ground truth is required; the others are optional (listed
/// in missing_topics when absent). Throws std::runtime_error (a
/// pelorus::RecordingError naming file and byte for a damaged file).
RunRecording load_recording(const std::string& recording, const Topics& topics);

}  // namespace pelorus::eval
