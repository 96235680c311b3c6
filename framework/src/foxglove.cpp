#include "foxglove.hpp"

#include <pelorus/abi/messages.h>
#include <spdlog/sinks/base_sink.h>
#include <spdlog/spdlog.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iostream>
#include <mutex>
#include <nlohmann/json.hpp>

#include "foxglove_ws.hpp"
#include "runtime.hpp"
#include "schema.hpp"

namespace pelorus::host {
namespace {

using json = nlohmann::json;
constexpr double kPi = 3.14159265358979323846;

// The JSON Schemas of @foxglove/schemas, by schema name.
const std::map<std::string, std::string>& foxglove_schemas() {
  static const std::map<std::string, std::string> m = {
#include "foxglove_schemas.inc"
  };
  return m;
}

// Plain JSON for the Plot panel: one message per SB-MPC decision.
const char* kDecisionSchema = R"({"title":"pelorus.views.Decision","type":"object",)"
                              R"("properties":{"timestamp":{"type":"object","properties":{)"
                              R"("sec":{"type":"integer"},"nsec":{"type":"integer"}}},)"
                              R"("active":{"type":"boolean"},"chosen":{"type":"integer"},)"
                              R"("course_offset_deg":{"type":"number"},)"
                              R"("speed_factor":{"type":"number"},"cost":{"type":"object"},)"
                              R"("obstacles":{"type":"integer"},"min_cpa_m":{"type":"number"},)"
                              R"("behaviours":{"type":"integer"}}})";

json stamp(uint64_t t) {
  return {{"sec", t / 1000000000ull}, {"nsec", t % 1000000000ull}};
}
json vec3(double x, double y, double z) {
  return {{"x", x}, {"y", y}, {"z", z}};
}
json yaw(double psi) {  // about z (down in NED): clockwise from north seen from above
  return {{"x", 0.0}, {"y", 0.0}, {"z", std::sin(psi / 2)}, {"w", std::cos(psi / 2)}};
}
json pose(double x, double y, double psi) {
  return {{"position", vec3(x, y, 0)}, {"orientation", yaw(psi)}};
}
json color(double r, double g, double b, double a = 1.0) {
  return {{"r", r}, {"g", g}, {"b", b}, {"a", a}};
}
double finite(double v) {
  return std::isfinite(v) ? v : 0.0;
}

json entity(uint64_t t, const std::string& frame, const std::string& id) {
  json e = {{"timestamp", stamp(t)},
            {"frame_id", frame},
            {"id", id},
            {"lifetime", {{"sec", 0}, {"nsec", 0}}},
            {"frame_locked", frame != "ned"},
            {"metadata", json::array()}};
  for (const char* k :
       {"arrows", "cubes", "spheres", "cylinders", "lines", "triangles", "texts", "models"})
    e[k] = json::array();
  return e;
}
// LINE_STRIP 0, LINE_LOOP 1; thickness in screen pixels so that a 10 m hull shows at 5 km.
json line(int type, json points, const json& c, double px = 2.0) {
  return {{"type", type},
          {"pose", pose(0, 0, 0)},
          {"thickness", px},
          {"scale_invariant", true},
          {"points", std::move(points)},
          {"color", c},
          {"colors", json::array()},
          {"indices", json::array()}};
}
json text(double x, double y, const std::string& s, const json& c) {
  return {{"pose", pose(x, y, 0)},   {"billboard", true}, {"font_size", 14.0},
          {"scale_invariant", true}, {"color", c},        {"text", s}};
}
json ship_outline(double x, double y, double psi, double length, double width) {
  // Body frame (x forward, y starboard): stern corners, shoulders, bow.
  const double l = std::max(length, 1.0) / 2, b = std::max(width, 0.5) / 2;
  const double pts[5][2] = {{-l, -b}, {l / 2, -b}, {l, 0}, {l / 2, b}, {-l, b}};
  json p = json::array();
  for (const auto& q : pts)
    p.push_back(vec3(x + q[0] * std::cos(psi) - q[1] * std::sin(psi),
                     y + q[0] * std::sin(psi) + q[1] * std::cos(psi), 0));
  return p;
}
json circle(double x, double y, double r) {
  json p = json::array();
  for (int i = 0; i < 72; ++i) {
    double a = 2 * kPi * i / 72;
    p.push_back(vec3(x + r * std::cos(a), y + r * std::sin(a), 0));
  }
  return p;
}
// The 2-sigma ellipse of a 2x2 position covariance [nn ne; en ee].
json ellipse(double x, double y, double nn, double ne, double ee) {
  const double tr = nn + ee, det = nn * ee - ne * ne;
  const double disc = std::sqrt(std::max(0.0, tr * tr / 4 - det));
  const double l1 = std::max(0.0, tr / 2 + disc), l2 = std::max(0.0, tr / 2 - disc);
  const double ang = 0.5 * std::atan2(2 * ne, nn - ee);
  json p = json::array();
  for (int i = 0; i < 48; ++i) {
    const double a = 2 * kPi * i / 48;
    const double u = 2 * std::sqrt(l1) * std::cos(a), v = 2 * std::sqrt(l2) * std::sin(a);
    p.push_back(vec3(x + u * std::cos(ang) - v * std::sin(ang),
                     y + u * std::sin(ang) + v * std::cos(ang), 0));
  }
  return p;
}
json scene(uint64_t t, json entities) {
  // Each update replaces the topic's picture: tracks that ended simply disappear.
  return {{"deletions", json::array({{{"timestamp", stamp(t)}, {"type", 1}, {"id", ""}}})},
          {"entities", std::move(entities)}};
}

std::string base64(const std::vector<uint8_t>& in) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    uint32_t v = uint32_t(in[i]) << 16 | uint32_t(in[i + 1]) << 8 | in[i + 2];
    for (int s = 18; s >= 0; s -= 6) out += k[(v >> s) & 63];
  }
  if (i < in.size()) {
    uint32_t v = uint32_t(in[i]) << 16 | (i + 1 < in.size() ? uint32_t(in[i + 1]) << 8 : 0);
    out += k[(v >> 18) & 63];
    out += k[(v >> 12) & 63];
    out += i + 1 < in.size() ? k[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

// WGS-84 radii of curvature (meridian, prime vertical) at latitude `lat`.
void radii(double lat, double& rm, double& rn) {
  const double a = 6378137.0, e2 = 6.69437999014e-3;
  const double s = 1 - e2 * std::sin(lat) * std::sin(lat);
  rm = a * (1 - e2) / (s * std::sqrt(s));
  rn = a / std::sqrt(s);
}

template <class T>
std::vector<T> items(const pel_span_t& s) {
  std::vector<T> v;
  if (!s.data || s.count == 0) return v;
  v.resize(s.count);
  for (uint32_t i = 0; i < s.count; ++i)
    std::memcpy(&v[i], static_cast<const uint8_t*>(s.data) + size_t(i) * s.stride,
                std::min<size_t>(sizeof(T), s.stride));
  return v;
}

std::string deg(double rad) {
  char b[32];
  std::snprintf(b, sizeof b, "%+.1f deg", rad * 180 / kPi);
  return b;
}

}  // namespace

// The host log as foxglove.Log: lines are queued here (any thread may log) and
// written by the graph's thread, stamped with the graph time when they are written.
class LogQueue : public spdlog::sinks::base_sink<std::mutex> {
 public:
  struct Line {
    int level;
    std::string name, text;
  };
  std::vector<Line> take() {
    std::lock_guard<std::mutex> lock(mutex_);
    return std::move(lines_);
  }

 protected:
  void sink_it_(const spdlog::details::log_msg& m) override {
    static const int levels[] = {1, 1, 2, 3, 4, 5, 0};  // trace .. critical, off
    lines_.push_back({levels[std::min<int>(m.level, 6)],
                      std::string(m.logger_name.data(), m.logger_name.size()),
                      std::string(m.payload.data(), m.payload.size())});
  }
  void flush_() override {}

 private:
  std::vector<Line> lines_;
};

struct FoxgloveViews::State {
  McapWriter* w;                         // null: live only
  FoxgloveServer* server;                // null: recording only
  std::map<std::string, uint32_t> live;  // view topic -> server channel
  FoxgloveViewOptions o;
  std::map<std::string, uint16_t> ch;       // view topic -> channel
  std::map<std::string, uint32_t> source;   // Pelorus schema -> the source that feeds it
  std::map<uint32_t, std::string> ignored;  // other sources
  std::map<std::string, uint32_t> seq;      // view topic -> next sequence
  uint64_t messages = 0;
  // Latest own-ship and guidance state (for transforms, fixes and the path).
  bool have_nav = false, have_latlon = false, have_guidance = false;
  pel_nav_state_t nav{};
  pel_guidance_reference_t guidance{};
  double own_length = 10, own_width = 4;  // until GroundTruth says
  int32_t last_behaviour = INT32_MIN;
  std::map<uint64_t, uint32_t> track_status;  // for confirm/terminate events
  // The radar picture of the revolution being assembled.
  std::vector<uint8_t> ppi;
  uint32_t revolution = UINT32_MAX;
  double ppi_range = 0;
  uint64_t ppi_time = 0;
  uint64_t last_time = 0;
  std::shared_ptr<LogQueue> log_queue;
  std::vector<std::shared_ptr<spdlog::logger>> log_attached;

  void drain_log(uint64_t t) {
    if (!log_queue) return;
    for (auto& l : log_queue->take()) log(t, l.level, l.name, l.text);
  }

  State(McapWriter* writer, FoxgloveServer* srv, FoxgloveViewOptions options)
      : w(writer), server(srv), o(options) {}

  void write(const std::string& topic, uint64_t t, const json& j) {
    const std::string text = j.dump(-1, ' ', false, json::error_handler_t::replace);
    if (auto it = ch.find(topic); w && it != ch.end()) {
      w->write_message(it->second, seq[topic]++, t, t,
                       reinterpret_cast<const uint8_t*>(text.data()), text.size());
      messages++;
    }
    if (auto it = live.find(topic); server && it != live.end())
      server->publish(it->second, t, text);
  }

  // Latitude/longitude of a NED point: from the origin if known, else relative to the
  // own ship's reported position (flat over the few km a picture spans).
  bool latlon(double n, double e, double& lat, double& lon) const {
    double lat0, lon0, n0, e0;
    if (o.has_origin) {
      lat0 = o.origin_lat_rad, lon0 = o.origin_lon_rad, n0 = 0, e0 = 0;
    } else if (have_latlon) {
      lat0 = nav.lat_rad, lon0 = nav.lon_rad, n0 = nav.north_m, e0 = nav.east_m;
    } else {
      return false;
    }
    double rm, rn;
    radii(lat0, rm, rn);
    lat = lat0 + (n - n0) / rm;
    lon = lon0 + (e - e0) / (rn * std::cos(lat0));
    return std::isfinite(lat) && std::isfinite(lon);
  }

  json fix(uint64_t t, const std::string& frame, double lat, double lon, double heading,
           const json& c) const {
    json cov = json::array();
    for (int i = 0; i < 9; ++i) cov.push_back(0.0);
    return {{"timestamp", stamp(t)},
            {"frame_id", frame},
            {"latitude", lat * 180 / kPi},
            {"longitude", lon * 180 / kPi},
            {"altitude", 0.0},
            {"position_covariance", cov},
            {"position_covariance_type", 0},
            {"heading", finite(heading)},
            {"color", c}};
  }

  void on_nav(const pel_nav_state_t& m, uint64_t t) {
    nav = m;
    have_nav = true;
    have_latlon = (m.valid & PEL_NAV_VALID_LATLON) && std::isfinite(m.lat_rad);
    // NED -> world (ENU-like, z up): (n, e, d) -> (e, n, -d), a half turn about (1, 1, 0).
    // Repeated with every fix so that a live client joining late or a seek finds it.
    const double h = std::sqrt(0.5);
    write("/foxglove/tf", t,
          {{"timestamp", stamp(t)},
           {"parent_frame_id", "world"},
           {"child_frame_id", "ned"},
           {"translation", vec3(0, 0, 0)},
           {"rotation", {{"x", h}, {"y", h}, {"z", 0.0}, {"w", 0.0}}}});
    write("/foxglove/tf", t,
          {{"timestamp", stamp(t)},
           {"parent_frame_id", "ned"},
           {"child_frame_id", "own_ship"},
           {"translation", vec3(finite(m.north_m), finite(m.east_m), 0)},
           {"rotation", yaw(finite(m.heading_rad))}});
    json hull = entity(t, "own_ship", "own_ship");
    hull["lines"].push_back(
        line(1, ship_outline(0, 0, 0, own_length, own_width), color(0.1, 0.5, 1.0), 3.0));
    hull["texts"].push_back(text(0, 0, "own ship", color(0.1, 0.5, 1.0)));
    write("/foxglove/own_ship", t, scene(t, json::array({hull})));
    double lat, lon;
    if (latlon(m.north_m, m.east_m, lat, lon))
      write("/foxglove/fix/own_ship", t,
            fix(t, "own_ship", lat, lon, m.heading_rad, color(0.1, 0.5, 1.0)));
  }

  void on_truth(const pel_ground_truth_t& m, uint64_t t) {
    json ents = json::array();
    for (const auto& v : items<pel_vessel_truth_t>(m.vessels)) {
      std::string name(v.name, strnlen(v.name, sizeof v.name));
      if (v.flags & PEL_VESSEL_OWN_SHIP) {
        if (v.length_m > 0) own_length = v.length_m;
        if (v.width_m > 0) own_width = v.width_m;
        continue;
      }
      json e = entity(t, "ned", "vessel/" + std::to_string(v.id));
      e["lines"].push_back(line(1,
                                ship_outline(finite(v.north_m), finite(v.east_m),
                                             finite(v.heading_rad), v.length_m, v.width_m),
                                color(0.6, 0.6, 0.6), 3.0));
      e["texts"].push_back(text(finite(v.north_m), finite(v.east_m),
                                name.empty() ? "vessel " + std::to_string(v.id) : name,
                                color(0.7, 0.7, 0.7)));
      e["metadata"].push_back({{"key", "speed_mps"}, {"value", std::to_string(v.speed_mps)}});
      ents.push_back(std::move(e));
      double lat, lon;
      if (latlon(v.north_m, v.east_m, lat, lon))
        write("/foxglove/fix/targets", t,
              fix(t, "vessel/" + std::to_string(v.id), lat, lon, v.heading_rad,
                  color(0.6, 0.6, 0.6)));
    }
    write("/foxglove/vessels", t, scene(t, std::move(ents)));
  }

  void on_tracks(const pel_tracks_t& m, uint64_t t) {
    json ents = json::array();
    for (const auto& k : items<pel_track_t>(m.tracks)) {
      auto prev = track_status.find(k.id);
      if (k.status == PEL_TRACK_CONFIRMED && (prev == track_status.end() || prev->second == 0))
        log(t, 2, "tracker", "track " + std::to_string(k.id) + " confirmed");
      if (k.status == PEL_TRACK_TERMINATED) {
        if (prev != track_status.end() && prev->second == PEL_TRACK_CONFIRMED)
          log(t, 2, "tracker", "track " + std::to_string(k.id) + " terminated");
        track_status.erase(k.id);
        continue;
      }
      track_status[k.id] = k.status;
      const double n = finite(k.state[0]), e = finite(k.state[1]);
      const json c =
          k.status == PEL_TRACK_CONFIRMED ? color(0.1, 0.9, 0.2) : color(0.95, 0.85, 0.1);
      json en = entity(t, "ned", "track/" + std::to_string(k.id));
      en["lines"].push_back(
          line(1, ellipse(n, e, finite(k.cov[0]), finite(k.cov[1]), finite(k.cov[5])), c));
      // Where the track will be in 60 s at its estimated velocity.
      en["lines"].push_back(line(0,
                                 json::array({vec3(n, e, 0), vec3(n + 60 * finite(k.state[2]),
                                                                  e + 60 * finite(k.state[3]), 0)}),
                                 c));
      char label[64];
      std::snprintf(label, sizeof label, "T%llu (%.2f)", static_cast<unsigned long long>(k.id),
                    finite(k.existence));
      en["texts"].push_back(text(n, e, label, c));
      en["metadata"].push_back({{"key", "existence"}, {"value", std::to_string(k.existence)}});
      ents.push_back(std::move(en));
      double lat, lon;
      if (latlon(n, e, lat, lon))
        write("/foxglove/fix/targets", t,
              fix(t, "track/" + std::to_string(k.id), lat, lon, k.course_rad, c));
    }
    write("/foxglove/tracks", t, scene(t, std::move(ents)));
  }

  void on_obstacles(const pel_obstacles_t& m, uint64_t t) {
    json ents = json::array();
    for (const auto& ob : items<pel_obstacle_t>(m.obstacles)) {
      const double n = finite(ob.north_m), e = finite(ob.east_m);
      const json c = ob.status == PEL_OBSTACLE_LOST ? color(0.6, 0.3, 0.3) : color(1.0, 0.5, 0.0);
      json en = entity(t, "ned", "obstacle/" + std::to_string(ob.id));
      // SB-MPC keeps d_safe + L_i / 2 from obstacle i.
      en["lines"].push_back(line(1, circle(n, e, o.d_safe_m + finite(ob.length_m) / 2), c));
      en["texts"].push_back(text(n, e, "O" + std::to_string(ob.id), c));
      ents.push_back(std::move(en));
    }
    write("/foxglove/obstacles", t, scene(t, std::move(ents)));
  }

  void on_command(const pel_colav_command_t& m, uint64_t t) {
    if (!have_nav) return;
    double chi, u;
    if (m.mode == PEL_COLAV_REFERENCES) {
      chi = m.course_ref_rad, u = m.speed_ref_mps;
    } else {
      chi = (have_guidance ? guidance.course_rad : nav.course_rad) + m.course_offset_rad;
      u = (have_guidance ? guidance.speed_mps : nav.speed_mps) * m.speed_factor;
    }
    chi = finite(chi), u = finite(u);
    // The chosen behaviour held over the horizon (SB-MPC's course-hold prediction).
    json pts = json::array();
    const int steps = 30;
    for (int i = 0; i <= steps; ++i) {
      const double dt = o.horizon_s * i / steps;
      pts.push_back(
          vec3(nav.north_m + u * dt * std::cos(chi), nav.east_m + u * dt * std::sin(chi), 0));
    }
    json en = entity(t, "ned", "path");
    en["lines"].push_back(
        line(0, std::move(pts), m.active ? color(1.0, 0.2, 0.8) : color(0.5, 0.5, 1.0)));
    write("/foxglove/path", t, scene(t, json::array({en})));
    if (m.behaviour != last_behaviour) {
      if (last_behaviour != INT32_MIN)
        log(t, 2, "colav",
            "behaviour " + std::to_string(m.behaviour) + ": course offset " +
                deg(m.course_offset_rad) + ", speed factor " + std::to_string(m.speed_factor) +
                (m.active ? "" : " (inactive)"));
      last_behaviour = m.behaviour;
    }
  }

  void on_diagnostics(const pel_colav_diagnostics_t& m, uint64_t t) {
    auto beh = items<pel_colav_behaviour_cost_t>(m.behaviours);
    auto obs = items<pel_colav_obstacle_diag_t>(m.obstacles);
    json j = {{"timestamp", stamp(t)},
              {"active", m.active != 0},
              {"chosen", m.chosen},
              {"behaviours", beh.size()},
              {"obstacles", obs.size()}};
    if (m.chosen >= 0 && size_t(m.chosen) < beh.size()) {
      const auto& b = beh[size_t(m.chosen)];
      j["course_offset_deg"] = finite(b.course_offset_rad) * 180 / kPi;
      j["speed_factor"] = finite(b.speed_factor);
      j["cost"] = {{"total", finite(b.total)},     {"collision", finite(b.collision)},
                   {"colregs", finite(b.colregs)}, {"transitional", finite(b.transitional)},
                   {"effort", finite(b.effort)},   {"grounding", finite(b.grounding)}};
    }
    double cpa = INFINITY;
    for (const auto& d : obs)
      if (std::isfinite(d.cpa_m)) cpa = std::min(cpa, d.cpa_m);
    if (std::isfinite(cpa)) j["min_cpa_m"] = cpa;
    write("/foxglove/decision", t, j);
  }

  // Spokes into a north-up PPI around the own ship; one image per revolution.
  void on_spokes(const pel_radar_spokes_t& m, uint64_t t) {
    const uint32_t px = std::max<uint32_t>(16, o.radar_image_px);
    if (m.revolution != revolution && !ppi.empty()) flush_ppi();
    if (ppi.empty()) ppi.assign(size_t(px) * px, 0);
    revolution = m.revolution;
    ppi_time = t;
    auto samples = items<uint8_t>(m.samples);
    for (const auto& s : items<pel_radar_spoke_t>(m.spokes)) {
      if (s.sample_count == 0 || size_t(s.sample_offset) + s.sample_count > samples.size())
        continue;
      ppi_range = std::max(ppi_range, s.range_m);
      const double b = s.bearing_rad;
      for (uint32_t i = 0; i < s.sample_count; ++i) {
        const double r = (i + 0.5) / s.sample_count * (px / 2.0);
        const int col = int(px / 2.0 + r * std::sin(b)), row = int(px / 2.0 - r * std::cos(b));
        if (col < 0 || row < 0 || col >= int(px) || row >= int(px)) continue;
        uint8_t& cell = ppi[size_t(row) * px + size_t(col)];
        cell = std::max(cell, samples[s.sample_offset + i]);
      }
    }
  }
  void flush_ppi() {
    if (ppi.empty()) return;
    const uint32_t px = std::max<uint32_t>(16, o.radar_image_px);
    write("/foxglove/radar", ppi_time,
          {{"timestamp", stamp(ppi_time)},
           {"frame_id", "own_ship"},
           {"width", px},
           {"height", px},
           {"encoding", "mono8"},
           {"step", px},
           {"data", base64(ppi)}});
    ppi.clear();
  }

  void log(uint64_t t, int level, const std::string& name, const std::string& message) {
    write("/foxglove/log", t,
          {{"timestamp", stamp(t)},
           {"level", level},
           {"message", message},
           {"name", name},
           {"file", ""},
           {"line", 0}});
  }
};

FoxgloveViewOptions view_options_from_config(const std::string& resolved_yaml) {
  FoxgloveViewOptions o;
  try {
    YAML::Node root = YAML::Load(resolved_yaml);
    if (!root.IsMap() || !root["nodes"] || !root["nodes"].IsMap()) return o;
    for (auto it = root["nodes"].begin(); it != root["nodes"].end(); ++it) {
      const YAML::Node n = it->second;
      if (!n.IsMap() || n["plugin"].as<std::string>("") != "org.pelorus.sbmpc") continue;
      if (n["params"] && n["params"].IsMap()) {
        o.d_safe_m = n["params"]["d_safe_m"].as<double>(o.d_safe_m);
        o.horizon_s = n["params"]["horizon_s"].as<double>(o.horizon_s);
      }
      break;
    }
  } catch (const YAML::Exception&) {
    // A recording of an older host, or none: the SB-MPC defaults.
  }
  if (!std::isfinite(o.d_safe_m) || o.d_safe_m < 0) o.d_safe_m = 185.2;
  if (!std::isfinite(o.horizon_s) || o.horizon_s <= 0) o.horizon_s = 300;
  return o;
}

FoxgloveViews::FoxgloveViews(McapWriter& writer, FoxgloveViewOptions options)
    : s_(std::make_unique<State>(&writer, nullptr, options)) {}
FoxgloveViews::FoxgloveViews(McapWriter* writer, FoxgloveServer* server,
                             FoxgloveViewOptions options)
    : s_(std::make_unique<State>(writer, server, options)) {}

void FoxgloveViews::add_channels() {
  const auto& schemas = foxglove_schemas();
  std::map<std::string, uint16_t> ids;
  auto schema = [&](const std::string& name) -> uint16_t {
    auto it = ids.find(name);
    if (it != ids.end()) return it->second;
    const std::string data = name == "pelorus.views.Decision" ? kDecisionSchema : schemas.at(name);
    return ids[name] = s_->w ? s_->w->add_schema(name, "jsonschema", data) : 0;
  };
  const std::pair<const char*, const char*> channels[] = {
      {"/foxglove/tf", "foxglove.FrameTransform"},
      {"/foxglove/own_ship", "foxglove.SceneUpdate"},
      {"/foxglove/vessels", "foxglove.SceneUpdate"},
      {"/foxglove/tracks", "foxglove.SceneUpdate"},
      {"/foxglove/obstacles", "foxglove.SceneUpdate"},
      {"/foxglove/path", "foxglove.SceneUpdate"},
      {"/foxglove/fix/own_ship", "foxglove.LocationFix"},
      {"/foxglove/fix/targets", "foxglove.LocationFix"},
      {"/foxglove/radar", "foxglove.RawImage"},
      {"/foxglove/log", "foxglove.Log"},
      {"/foxglove/decision", "pelorus.views.Decision"},
  };
  for (const auto& [topic, type] : channels) {
    if (s_->w)
      s_->ch[topic] = s_->w->add_channel(schema(type), topic, "json", {{"view", "foxglove"}});
    if (s_->server) {
      const std::string data =
          std::string(type) == "pelorus.views.Decision" ? kDecisionSchema : schemas.at(type);
      s_->live[topic] = s_->server->add_channel(topic, type, data);
    }
  }
}

void FoxgloveViews::attach_log(const std::vector<std::shared_ptr<spdlog::logger>>& loggers) {
  if (!s_->log_queue) {
    s_->log_queue = std::make_shared<LogQueue>();
    s_->log_queue->set_level(spdlog::level::info);
  }
  for (const auto& l : loggers) {
    if (!l ||
        std::find(s_->log_attached.begin(), s_->log_attached.end(), l) != s_->log_attached.end())
      continue;
    l->sinks().push_back(s_->log_queue);
    s_->log_attached.push_back(l);
  }
}

void FoxgloveViews::on_message(uint32_t source, const std::string& schema, const void* msg,
                               uint64_t log_time) {
  s_->last_time = std::max(s_->last_time, log_time);
  s_->drain_log(log_time);
  auto [it, fresh] = s_->source.emplace(schema, source);
  if (!fresh && it->second != source) {
    s_->ignored.emplace(source, schema);
    return;
  }
  // Copies: a message from a plugin built against an older minor may be shorter.
  auto as = [&](auto& out) {
    pel_header_t h;
    std::memcpy(&h, msg, sizeof h);
    std::memset(&out, 0, sizeof out);
    std::memcpy(&out, msg, std::min<size_t>(sizeof out, h.struct_size));
  };
  if (schema == PEL_SCHEMA_NAV_STATE) {
    pel_nav_state_t m;
    as(m);
    s_->on_nav(m, log_time);
  } else if (schema == PEL_SCHEMA_GROUND_TRUTH) {
    pel_ground_truth_t m;
    as(m);
    s_->on_truth(m, log_time);
  } else if (schema == PEL_SCHEMA_TRACKS) {
    pel_tracks_t m;
    as(m);
    s_->on_tracks(m, log_time);
  } else if (schema == PEL_SCHEMA_OBSTACLES) {
    pel_obstacles_t m;
    as(m);
    s_->on_obstacles(m, log_time);
  } else if (schema == PEL_SCHEMA_GUIDANCE_REFERENCE) {
    as(s_->guidance);
    s_->have_guidance = true;
  } else if (schema == PEL_SCHEMA_COLAV_COMMAND) {
    pel_colav_command_t m;
    as(m);
    s_->on_command(m, log_time);
  } else if (schema == PEL_SCHEMA_COLAV_DIAGNOSTICS) {
    pel_colav_diagnostics_t m;
    as(m);
    s_->on_diagnostics(m, log_time);
  } else if (schema == PEL_SCHEMA_RADAR_SPOKES) {
    pel_radar_spokes_t m;
    as(m);
    s_->on_spokes(m, log_time);
  }
}

void FoxgloveViews::log(uint64_t log_time, int level, const std::string& name,
                        const std::string& message) {
  s_->log(log_time, level, name, message);
}

void FoxgloveViews::finish() {
  // Detach first: nothing may reach the writer once the recording closes.
  for (const auto& l : s_->log_attached) {
    auto& sinks = l->sinks();
    sinks.erase(std::remove(sinks.begin(), sinks.end(),
                            std::static_pointer_cast<spdlog::sinks::sink>(s_->log_queue)),
                sinks.end());
  }
  s_->log_attached.clear();
  s_->drain_log(s_->last_time);
  s_->flush_ppi();
}

FoxgloveViews::~FoxgloveViews() {
  finish();
}

uint64_t FoxgloveViews::messages() const {
  return s_->messages;
}

const std::map<uint32_t, std::string>& FoxgloveViews::ignored_sources() const {
  return s_->ignored;
}

int export_foxglove(const std::string& in, const std::string& out, bool recover,
                    const std::optional<std::pair<double, double>>& origin_deg,
                    McapCompression compression) {
  McapReader r;
  std::string err;
  if (!r.open(in, &err)) {
    std::cerr << "error: " << err << "\n";
    return kExitRuntime;
  }
  // Verify first: a CRC mismatch shows only at the end of the data.
  r.set_recover(recover);
  if (!r.verify(&err)) {
    std::cerr << "error: " << in << ": " << err << "\n";
    return kExitRuntime;
  }
  if (!r.integrity().missing.empty())
    std::cerr << "warning: " << in << ": " << r.integrity().missing << "; exporting the messages "
              << "before byte " << r.integrity().end_of_data << "\n";
  std::map<std::string, std::string> run;
  if (auto md = r.metadata().find("pelorus.run"); md != r.metadata().end()) run = md->second;
  FoxgloveViewOptions o = view_options_from_config(run.count("config") ? run["config"] : "");
  if (origin_deg) {
    o.has_origin = true;
    o.origin_lat_rad = origin_deg->first * kPi / 180;
    o.origin_lon_rad = origin_deg->second * kPi / 180;
  }
  McapWriter w;
  if (!w.open(out, &err, {compression})) {
    std::cerr << "error: " << err << "\n";
    return kExitRuntime;
  }
  if (!run.empty()) w.add_metadata("pelorus.run", run);
  FoxgloveViews v(w, o);
  v.add_channels();
  bool first = true;
  std::map<std::string, size_t> skipped;
  bool ok = r.for_each(
      [&](const McapMessage& m) {
        if (first) {
          first = false;
          std::string what = "run";
          if (run.count("seed")) what += " seed " + run["seed"];
          if (run.count("clock")) what += ", " + run["clock"] + " clock";
          if (run.count("host_version")) what += ", pelorus " + run["host_version"];
          v.log(m.log_time, 2, "pelorus", what + " (from " + in + ")");
        }
        auto ch = r.channels().find(m.channel);
        if (ch == r.channels().end()) return;
        if (ch->second.encoding == "json") {  // host events such as /_pelorus/links
          json j = json::parse(m.data, m.data + m.size, nullptr, false);
          if (j.is_object() && j.contains("status") && j["status"].is_string() &&
              j.contains("connection") && j["connection"].is_string())
            v.log(m.log_time, j["status"] == "lost" ? 3 : 2, "links",
                  "link " + j["connection"].get<std::string>() + " " +
                      j["status"].get<std::string>());
          return;
        }
        auto sc = r.schemas().find(ch->second.schema_id);
        if (sc == r.schemas().end()) return;
        const std::string sname = sc->second.name.substr(0, sc->second.name.rfind('/'));
        const Schema* s = find_schema(sname);
        if (!s) return;
        MessageBuffer buf;
        std::string e;
        if (!deserialise(*s, m.data, m.size, buf, &e)) {
          skipped[ch->second.topic]++;
          return;
        }
        v.on_message(m.channel, sname, buf.view(), m.log_time);
      },
      &err);
  if (!ok) {
    std::cerr << "error: " << in << ": " << err << "\n";
    w.close();
    return kExitRuntime;
  }
  v.finish();
  for (const auto& [topic, n] : skipped)
    std::cerr << "warning: " << n << " malformed messages on " << topic << " skipped\n";
  for (const auto& [id, schema] : v.ignored_sources()) {
    auto ch = r.channels().find(uint16_t(id));
    std::cerr << "note: " << (ch != r.channels().end() ? ch->second.topic : std::to_string(id))
              << " (" << schema << ") is not drawn: an earlier topic of that schema feeds the "
              << "views\n";
  }
  if (!w.close()) {
    std::cerr << "error: " << w.error() << "\n";
    return kExitRuntime;
  }
  std::cout << "wrote " << v.messages() << " Foxglove messages on " << w.stats().channels
            << " channels to " << out << "\n";
  return kExitOk;
}

}  // namespace pelorus::host
