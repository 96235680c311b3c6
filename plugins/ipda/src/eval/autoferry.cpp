#include "pelorus/ipda/autoferry.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "pelorus/ipda/json.hpp"

namespace pelorus::ipda {
namespace fs = std::filesystem;
namespace {

std::string find_file(const std::string& dir, const std::string& suffix) {
  std::vector<std::string> hits;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    if (n.size() >= suffix.size() &&
        n.compare(n.size() - suffix.size(), suffix.size(), suffix) == 0)
      hits.push_back(e.path().string());
  }
  std::sort(hits.begin(), hits.end());
  return hits.empty() ? std::string() : hits.front();
}

bool number_at(const json::Value* v, double* out) {
  return v && json::finite_number(*v, out);
}

// The member `key` of `v`, or nullptr if `v` is not an object or has no such key.
const json::Value* member(const json::Value& v, const char* key) {
  if (!v.is_object()) return nullptr;
  auto it = v.find(key);
  return it == v.end() ? nullptr : &*it;
}

struct Sample {
  double t, n, e;
};

}  // namespace

std::vector<std::string> autoferry_scenario_dirs(const std::string& dir) {
  if (!find_file(dir, "_detections.json").empty()) return {dir};
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (e.is_directory() && !find_file(e.path().string(), "_detections.json").empty())
      out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

bool load_autoferry_scenario(const std::string& dir, AutoferryScenario* out, std::string* error,
                             int sensor_id) {
  const std::string det_path = find_file(dir, "_detections.json");
  const std::string gt_path = find_file(dir, "_groundTruth.json");
  if (det_path.empty() || gt_path.empty()) {
    *error = dir + ": no *_detections.json / *_groundTruth.json pair";
    return false;
  }
  json::Value det, gt;
  if (!json::parse_file(det_path, &det, error) || !json::parse_file(gt_path, &gt, error))
    return false;
  if (!det.is_array()) {
    *error = det_path + ": top level is not an array";
    return false;
  }
  if (!gt.is_array() || gt.size() != det.size()) {
    *error = gt_path + ": not an array of the same length as " + det_path;
    return false;
  }
  out->name = fs::path(dir).filename().string();
  if (out->name.empty()) out->name = fs::path(dir).parent_path().filename().string();
  out->scans.clear();

  // Ground truth of every entry, for velocities.
  std::map<int, std::vector<Sample>> tracks;
  auto truth_of = [&](size_t i, std::vector<TruthPoint>* pts) -> bool {
    const json::Value& list = gt[i];
    if (!list.is_array()) {
      *error = gt_path + ": entry " + std::to_string(i) + " is not a list";
      return false;
    }
    for (const json::Value& t : list) {
      double id = 0, tt = 0, n = 0, e = 0;
      const json::Value* pos = member(t, "position");
      if (!number_at(member(t, "targetID"), &id) || !number_at(member(t, "time"), &tt) || !pos ||
          !pos->is_array() || pos->size() < 2 || !number_at(&(*pos)[0], &n) ||
          !number_at(&(*pos)[1], &e)) {
        *error = gt_path + ": entry " + std::to_string(i) +
                 ": target needs numeric targetID, time, position[N,E]";
        return false;
      }
      if (pts) {
        TruthPoint p;
        p.id = static_cast<int>(id);
        p.north = n;
        p.east = e;
        pts->push_back(p);
      }
      tracks[static_cast<int>(id)].push_back({tt, n, e});
    }
    return true;
  };

  for (size_t i = 0; i < det.size(); ++i) {
    const json::Value& d = det[i];
    const std::string where = det_path + ": entry " + std::to_string(i);
    double sid = 0;
    if (!number_at(member(d, "sensorID"), &sid)) {
      *error = where + ": no numeric sensorID";
      return false;
    }
    if (static_cast<int>(sid) != sensor_id) {
      if (!truth_of(i, nullptr)) return false;
      continue;
    }
    AutoferryScan s;
    const json::Value* own = member(d, "ownshipPosition");
    if (!number_at(member(d, "time"), &s.time_s) || !own || !own->is_array() || own->size() < 2 ||
        !number_at(&(*own)[0], &s.own_north) || !number_at(&(*own)[1], &s.own_east)) {
      *error = where + ": needs numeric time and ownshipPosition[N,E]";
      return false;
    }
    const json::Value* m = member(d, "measurement");
    if (!m || !m->is_array()) {
      *error = where + ": measurement is not an array";
      return false;
    }
    // 2xM [[north...], [east...]]; a single detection is stored as [n, e]
    // (MATLAB squeezes 2x1), no detection as [] or [[], []].
    if (m->size() == 2 && (*m)[0].is_number()) {
      double n = 0, e = 0;
      if (!number_at(&(*m)[0], &n) || !number_at(&(*m)[1], &e)) {
        *error = where + ": measurement is not numeric";
        return false;
      }
      s.plots.emplace_back(n + s.own_north, e + s.own_east);
    } else if (m->size() == 2) {
      const json::Value& ns = (*m)[0];
      const json::Value& es = (*m)[1];
      if (!ns.is_array() || !es.is_array() || ns.size() != es.size()) {
        *error = where + ": measurement rows differ in length";
        return false;
      }
      for (size_t k = 0; k < ns.size(); ++k) {
        double n = 0, e = 0;
        if (!number_at(&ns[k], &n) || !number_at(&es[k], &e)) {
          *error = where + ": measurement column " + std::to_string(k) + " is not numeric";
          return false;
        }
        s.plots.emplace_back(n + s.own_north, e + s.own_east);
      }
    } else if (!m->empty()) {
      *error = where + ": measurement is neither 2xM nor [n, e]";
      return false;
    }
    if (!truth_of(i, &s.truth)) return false;
    out->scans.push_back(std::move(s));
  }
  std::sort(out->scans.begin(), out->scans.end(),
            [](const AutoferryScan& a, const AutoferryScan& b) { return a.time_s < b.time_s; });

  // Truth velocity: difference of the samples nearest t - 1 s and t + 1 s.
  for (auto& [id, v] : tracks) {
    std::sort(v.begin(), v.end(), [](const Sample& a, const Sample& b) { return a.t < b.t; });
  }
  auto nearest = [](const std::vector<Sample>& v, double t) {
    auto it =
        std::lower_bound(v.begin(), v.end(), t, [](const Sample& s, double x) { return s.t < x; });
    if (it == v.end()) return v.back();
    if (it != v.begin() && std::abs((it - 1)->t - t) < std::abs(it->t - t)) return *(it - 1);
    return *it;
  };
  for (AutoferryScan& s : out->scans) {
    for (TruthPoint& p : s.truth) {
      const auto& v = tracks[p.id];
      const Sample a = nearest(v, s.time_s - 1.0), b = nearest(v, s.time_s + 1.0);
      if (b.t - a.t > 0.5) {
        p.v_north = (b.n - a.n) / (b.t - a.t);
        p.v_east = (b.e - a.e) / (b.t - a.t);
        p.has_velocity = true;
      }
    }
  }
  return true;
}

int64_t unix_to_ns(double t_s) {
  return static_cast<int64_t>(std::llround(t_s * 1e9));
}

Scan make_tracker_scan(const AutoferryScan& s, const PlotNoise& noise) {
  Scan scan;
  scan.stamp_ns = unix_to_ns(s.time_s);
  for (const Vec2& z : s.plots) {
    Plot p;
    p.north = z(0);
    p.east = z(1);
    p.sensor_north = s.own_north;
    p.sensor_east = s.own_east;
    p.sigma_range = noise.sigma_range_m;
    p.sigma_bearing = noise.sigma_bearing_rad;
    const Mat2 R = polar_to_ned_covariance_at(z(0) - s.own_north, z(1) - s.own_east,
                                              noise.sigma_range_m, noise.sigma_bearing_rad);
    p.cov_ne = {R(0, 0), R(0, 1), R(1, 0), R(1, 1)};
    scan.plots.push_back(p);
  }
  return scan;
}

std::string tracks_out_line(double time_s, const std::vector<OutputTrack>& tracks) {
  nlohmann::ordered_json o;
  // Microsecond resolution, as the recorder's timestamps.
  o["time"] = std::round(time_s * 1e6) / 1e6;
  o["tracks"] = nlohmann::ordered_json::array();
  for (const auto& t : tracks) {
    o["tracks"].push_back({{"id", t.id},
                           {"north", t.north},
                           {"east", t.east},
                           {"vn", t.v_north},
                           {"ve", t.v_east},
                           {"existence", t.existence}});
  }
  return o.dump();
}

ReplayResult replay_autoferry(const AutoferryScenario& sc, const TrackerParams& params,
                              const PlotNoise& noise, const EvalParams& eval, bool keep_lines,
                              const TrackerFactory& make) {
  ReplayResult r;
  const std::unique_ptr<Tracker> core = make ? make(params) : std::make_unique<Tracker>(params);
  Tracker& tracker = *core;
  Evaluator ev(eval);
  double busy_s = 0.0;
  for (const AutoferryScan& s : sc.scans) {
    const Scan scan = make_tracker_scan(s, noise);
    const auto t0 = std::chrono::steady_clock::now();
    const ScanResult res = tracker.process(scan);
    busy_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.rejections += res.rejections.size();
    std::vector<EstimatePoint> pts;
    std::vector<OutputTrack> outs;
    for (const TrackEstimate& t : res.confirmed) {
      pts.push_back({t.id, t.x(0), t.x(2), t.x(1), t.x(3)});
      outs.push_back({t.id, t.x(0), t.x(2), t.x(1), t.x(3), t.existence});
    }
    ev.add_scan(s.time_s, s.truth, pts);
    if (keep_lines) r.tracks_lines.push_back(tracks_out_line(s.time_s, outs));
  }
  r.eval = ev.finish();
  r.ms_per_scan = sc.scans.empty() ? 0.0 : 1e3 * busy_s / static_cast<double>(sc.scans.size());
  return r;
}

}  // namespace pelorus::ipda
