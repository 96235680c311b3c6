#include "pelorus/eval/recording.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <pelorus/sdk/recording.hpp>
#include <stdexcept>

namespace pelorus::eval {

namespace {

// Non-finite values are kept as NaN, so that a broken message is visible in the
// metrics instead of being read as zero or as a huge number.
double finite_or_nan(double v) {
  return std::isfinite(v) ? v : std::nan("");
}
// Optional figures (a reference the controller does not use, a size not given): 0 unless finite.
double finite_or_zero(double v) {
  return std::isfinite(v) ? v : 0.0;
}

double stamp_s(const pel_header_t& h) {
  return double(h.stamp_ns) * 1e-9;
}

}  // namespace

void add_truth(const pel_ground_truth_t& m, RunRecording& r) {
  TruthFrame f;
  f.t_s = stamp_s(m.header);
  for (const pel_vessel_truth_t& v : Span<pel_vessel_truth_t>(m.vessels)) {
    VesselState s;
    s.north_m = finite_or_nan(v.north_m);
    s.east_m = finite_or_nan(v.east_m);
    s.heading_rad = finite_or_nan(v.heading_rad);
    s.course_rad = finite_or_nan(v.course_rad);
    s.speed_mps = finite_or_nan(v.speed_mps);
    s.v_north_mps = finite_or_nan(v.v_north_mps);
    s.v_east_mps = finite_or_nan(v.v_east_mps);
    f.ids.push_back(v.id);
    f.states.push_back(s);
    auto it = std::find_if(r.vessels.begin(), r.vessels.end(),
                           [&](const VesselInfo& i) { return i.id == v.id; });
    if (it == r.vessels.end()) {
      VesselInfo info;
      info.id = v.id;
      info.own_ship = (v.flags & PEL_VESSEL_OWN_SHIP) != 0;
      info.name = std::string(v.name, strnlen(v.name, sizeof v.name));
      info.length_m = finite_or_zero(v.length_m);
      info.width_m = finite_or_zero(v.width_m);
      r.vessels.push_back(info);
    }
  }
  r.frames.push_back(std::move(f));
}

void add_colav(const pel_colav_command_t& m, RunRecording& r) {
  ColavSample c;
  c.t_s = stamp_s(m.header);
  c.mode = m.mode;
  c.active = m.active != 0;
  c.course_offset_rad = finite_or_nan(m.course_offset_rad);
  c.speed_factor = finite_or_nan(m.speed_factor);
  c.course_ref_rad = finite_or_zero(m.course_ref_rad);
  c.speed_ref_mps = finite_or_zero(m.speed_ref_mps);
  c.behaviour = m.behaviour;
  r.colav.push_back(c);
}

void add_guidance(const pel_guidance_reference_t& m, RunRecording& r) {
  GuidanceSample g;
  g.t_s = stamp_s(m.header);
  g.course_rad = finite_or_nan(m.course_rad);
  g.speed_mps = finite_or_nan(m.speed_mps);
  g.cross_track_m = finite_or_nan(m.cross_track_m);
  g.leg = m.leg;
  g.finished = m.finished != 0;
  r.guidance.push_back(g);
}

void add_diagnostics(const pel_colav_diagnostics_t& m, RunRecording& r) {
  DiagFrame d;
  d.t_s = stamp_s(m.header);
  d.chosen = m.chosen;
  for (const pel_colav_behaviour_cost_t& b : Span<pel_colav_behaviour_cost_t>(m.behaviours)) {
    d.course_offset_rad.push_back(finite_or_nan(b.course_offset_rad));
    d.speed_factor.push_back(finite_or_nan(b.speed_factor));
    d.total.push_back(finite_or_nan(b.total));
  }
  r.diagnostics.push_back(std::move(d));
}

void add_tracks(const pel_tracks_t& m, RunRecording& r) {
  const double t = stamp_s(m.header);
  ++r.track_messages;
  for (const pel_track_t& tr : Span<pel_track_t>(m.tracks)) {
    TrackPoint p;
    p.t_s = t;
    p.id = tr.id;
    p.status = tr.status;
    p.north_m = tr.state[0];
    p.east_m = tr.state[1];
    r.tracks.push_back(p);
  }
}

RunRecording load_recording(const std::string& recording, const Topics& topics) {
  RunRecording r;
  RecordingReader rec(recording);
  // Where several channels carry a schema, the port of the role that publishes it
  // (sdk/kinds.hpp) says which: a tracker's "tracks", not its "preliminary".
  // An exception from a callback (a bad value) ends the pass; name the message.
  auto at = [&](const MessageInfo& i, auto fn) {
    try {
      fn();
    } catch (const std::exception& e) {
      throw std::runtime_error(recording + ": topic " + i.channel->topic + ", message at byte " +
                               std::to_string(i.offset) + ": " + e.what());
    }
  };
  const size_t truth = rec.subscribe<pel_ground_truth_t>(
      [&](const pel_ground_truth_t& m, const MessageInfo& i) { at(i, [&] { add_truth(m, r); }); },
      topics.truth, "truth");
  struct Optional {
    size_t index;
    const std::string& topic;
    const char* schema;
  };
  const Optional optional[] = {
      {rec.subscribe<pel_colav_command_t>(
           [&](const auto& m, const MessageInfo&) { add_colav(m, r); }, topics.colav, "colav"),
       topics.colav, PEL_SCHEMA_COLAV_COMMAND},
      {rec.subscribe<pel_guidance_reference_t>(
           [&](const auto& m, const MessageInfo&) { add_guidance(m, r); }, topics.guidance,
           "guidance"),
       topics.guidance, PEL_SCHEMA_GUIDANCE_REFERENCE},
      {rec.subscribe<pel_colav_diagnostics_t>(
           [&](const auto& m, const MessageInfo&) { add_diagnostics(m, r); }, topics.diagnostics,
           "diagnostics"),
       topics.diagnostics, PEL_SCHEMA_COLAV_DIAGNOSTICS},
      {rec.subscribe<pel_tracks_t>([&](const auto& m, const MessageInfo&) { add_tracks(m, r); },
                                   topics.tracks, "tracks"),
       topics.tracks, PEL_SCHEMA_TRACKS}};
  rec.read();
  if (!rec.selected(truth) || r.frames.empty())
    throw std::runtime_error(
        recording + ": no " +
        (topics.truth.empty() ? std::string(PEL_SCHEMA_GROUND_TRUTH) : topics.truth) + " messages");
  for (const auto& o : optional)
    if (!rec.selected(o.index)) r.missing_topics.push_back(o.topic.empty() ? o.schema : o.topic);
  auto by_t = [](const auto& a, const auto& b) { return a.t_s < b.t_s; };
  std::stable_sort(r.frames.begin(), r.frames.end(), by_t);
  std::stable_sort(r.colav.begin(), r.colav.end(), by_t);
  std::stable_sort(r.guidance.begin(), r.guidance.end(), by_t);
  std::stable_sort(r.diagnostics.begin(), r.diagnostics.end(), by_t);
  return r;
}

}  // namespace pelorus::eval
