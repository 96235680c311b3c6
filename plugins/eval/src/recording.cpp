#include "pelorus/eval/recording.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include "pelorus/eval/process.hpp"

namespace pelorus::eval {

namespace {

double need(const Json& j, const char* key) {
  const Json* v = j.find(key);
  if (!v) throw std::runtime_error(std::string("missing field '") + key + "'");
  // export writes non-finite doubles as null; keep them as NaN so a broken
  // message is visible in the metrics instead of being read as zero.
  if (v->is_null()) return std::nan("");
  return v->number();
}

double stamp_s(const Json& j) {
  const Json* v = j.find("header.stamp_ns");
  if (!v || !v->is_number()) v = j.find("log_time_ns");
  if (!v || !v->is_number()) throw std::runtime_error("missing field 'header.stamp_ns'");
  return v->number() * 1e-9;
}

const Json::Array& need_array(const Json& j, const char* key) {
  const Json* v = j.find(key);
  if (!v || !v->is_array()) throw std::runtime_error(std::string("missing array '") + key + "'");
  return v->items();
}

}  // namespace

void add_truth_line(const Json& j, RunRecording& r) {
  TruthFrame f;
  f.t_s = stamp_s(j);
  for (const auto& v : need_array(j, "vessels")) {
    uint32_t id = uint32_t(need(v, "id"));
    VesselState s;
    s.north_m = need(v, "north_m");
    s.east_m = need(v, "east_m");
    s.heading_rad = need(v, "heading_rad");
    s.course_rad = need(v, "course_rad");
    s.speed_mps = need(v, "speed_mps");
    s.v_north_mps = need(v, "v_north_mps");
    s.v_east_mps = need(v, "v_east_mps");
    f.ids.push_back(id);
    f.states.push_back(s);
    auto it = std::find_if(r.vessels.begin(), r.vessels.end(),
                           [&](const VesselInfo& i) { return i.id == id; });
    if (it == r.vessels.end()) {
      VesselInfo info;
      info.id = id;
      info.own_ship = (uint32_t(need(v, "flags")) & 1u) != 0;
      const Json* n = v.find("name");
      info.name = (n && n->is_string()) ? n->str() : "vessel " + std::to_string(id);
      info.length_m = v.num_or("length_m", 0);
      info.width_m = v.num_or("width_m", 0);
      r.vessels.push_back(info);
    }
  }
  r.frames.push_back(std::move(f));
}

void add_colav_line(const Json& j, RunRecording& r) {
  ColavSample c;
  c.t_s = stamp_s(j);
  c.mode = uint32_t(j.num_or("mode", 0));
  c.active = j.num_or("active", 0) != 0;
  c.course_offset_rad = need(j, "course_offset_rad");
  c.speed_factor = need(j, "speed_factor");
  c.course_ref_rad = j.num_or("course_ref_rad", 0);
  c.speed_ref_mps = j.num_or("speed_ref_mps", 0);
  c.behaviour = int(j.num_or("behaviour", -1));
  r.colav.push_back(c);
}

void add_guidance_line(const Json& j, RunRecording& r) {
  GuidanceSample g;
  g.t_s = stamp_s(j);
  g.course_rad = need(j, "course_rad");
  g.speed_mps = need(j, "speed_mps");
  g.cross_track_m = need(j, "cross_track_m");
  g.leg = uint32_t(j.num_or("leg", 0));
  g.finished = j.num_or("finished", 0) != 0;
  r.guidance.push_back(g);
}

void add_diagnostics_line(const Json& j, RunRecording& r) {
  DiagFrame d;
  d.t_s = stamp_s(j);
  d.chosen = int(j.num_or("chosen", -1));
  for (const auto& b : need_array(j, "behaviours")) {
    d.course_offset_rad.push_back(need(b, "course_offset_rad"));
    d.speed_factor.push_back(need(b, "speed_factor"));
    d.total.push_back(need(b, "total"));
  }
  r.diagnostics.push_back(std::move(d));
}

void add_tracks_line(const Json& j, RunRecording& r) {
  double t = stamp_s(j);
  ++r.track_messages;
  for (const auto& tr : need_array(j, "tracks")) {
    TrackPoint p;
    p.t_s = t;
    p.id = uint64_t(need(tr, "id"));
    p.status = uint32_t(need(tr, "status"));
    const auto& st = need_array(tr, "state");
    if (st.size() < 2) throw std::runtime_error("track state has fewer than 2 elements");
    p.north_m = st[0].number();
    p.east_m = st[1].number();
    r.tracks.push_back(p);
  }
}

RunRecording load_recording(const std::string& exe, const std::string& recording,
                            const Topics& topics, const std::string& log_path) {
  {
    std::ifstream probe(recording);
    if (!probe) throw std::runtime_error("recording " + recording + " does not exist");
  }
  RunRecording r;
  auto read = [&](const std::string& topic, void (*fn)(const Json&, RunRecording&), bool required) {
    if (topic.empty()) return;
    size_t line_no = 0;
    int rc = run_process_lines(
        {exe, "export", recording, "--topic", topic, "--format", "jsonl"},
        [&](const std::string& line) {
          ++line_no;
          if (line.empty()) return;
          try {
            fn(Json::parse(line), r);
          } catch (const std::exception& e) {
            throw std::runtime_error(recording + ": topic " + topic + ", message " +
                                     std::to_string(line_no) + ": " + e.what());
          }
        },
        log_path);
    if (rc != 0) {
      // export exits 1 for a topic that is not in the file (see its --list).
      if (required)
        throw std::runtime_error("cannot export " + topic + " from " + recording + " (exit " +
                                 std::to_string(rc) + ", see " + log_path + ")");
      r.missing_topics.push_back(topic);
    }
  };
  read(topics.truth, &add_truth_line, true);
  if (r.frames.empty()) throw std::runtime_error(recording + ": no " + topics.truth + " messages");
  read(topics.colav, &add_colav_line, false);
  read(topics.guidance, &add_guidance_line, false);
  read(topics.diagnostics, &add_diagnostics_line, false);
  read(topics.tracks, &add_tracks_line, false);
  auto by_t = [](const auto& a, const auto& b) { return a.t_s < b.t_s; };
  std::stable_sort(r.frames.begin(), r.frames.end(), by_t);
  std::stable_sort(r.colav.begin(), r.colav.end(), by_t);
  std::stable_sort(r.guidance.begin(), r.guidance.end(), by_t);
  std::stable_sort(r.diagnostics.begin(), r.diagnostics.end(), by_t);
  return r;
}

}  // namespace pelorus::eval
