#include "pelorus/eval/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include "pelorus/eval/campaign.hpp"
#include "pelorus/eval/png.hpp"

namespace pelorus::eval {

namespace fs = std::filesystem;

std::string xml_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '"':
        o += "&quot;";
        break;
      case '\'':
        o += "&#39;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

namespace {

const char* kPalette[] = {"#d62728", "#ff7f0e", "#9467bd", "#8c564b",
                          "#e377c2", "#17becf", "#bcbd22", "#7f7f7f"};
const char* kOwn = "#1f77b4";

std::string f1(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", v);
  return b;
}

// Axis box mapping data to pixels.
struct Frame {
  double W, H, ml = 64, mr = 16, mt = 34, mb = 46;
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  Frame(double w, double h) : W(w), H(h) {}
  double pw() const { return W - ml - mr; }
  double ph() const { return H - mt - mb; }
  double X(double x) const { return ml + (x - x0) / (x1 - x0) * pw(); }
  double Y(double y) const { return H - mb - (y - y0) / (y1 - y0) * ph(); }
  void fit(double a0, double a1, double b0, double b1) {
    if (!(a1 > a0)) a0 -= 1, a1 += 1;
    if (!(b1 > b0)) b0 -= 1, b1 += 1;
    x0 = a0, x1 = a1, y0 = b0, y1 = b1;
  }
  // Same metres per pixel on both axes (trajectories).
  void equalise() {
    double sx = (x1 - x0) / pw(), sy = (y1 - y0) / ph(), s = std::max(sx, sy);
    double cx = (x0 + x1) / 2, cy = (y0 + y1) / 2;
    x0 = cx - s * pw() / 2, x1 = cx + s * pw() / 2;
    y0 = cy - s * ph() / 2, y1 = cy + s * ph() / 2;
  }
};

double nice_step(double range) {
  double raw = range / 6;
  double p = std::pow(10, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (raw <= m * p) return m * p;
  return 10 * p;
}

std::string open_svg(double w, double h, const std::string& title) {
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << w << "\" height=\"" << h
    << "\" viewBox=\"0 0 " << w << " " << h
    << "\" font-family=\"Helvetica, Arial, sans-serif\" font-size=\"11\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    << "<text x=\"" << w / 2 << "\" y=\"18\" text-anchor=\"middle\" font-size=\"13\" "
    << "font-weight=\"bold\">"
    << xml_escape(title.size() > size_t(w / 7.5) ? title.substr(0, size_t(w / 7.5) - 3) + "..."
                                                 : title)
    << "</text>\n";
  return o.str();
}

std::string axes(const Frame& f, const std::string& xlabel, const std::string& ylabel) {
  std::ostringstream o;
  o << "<g stroke=\"#ccc\" stroke-width=\"0.5\">\n";
  double sx = nice_step(f.x1 - f.x0), sy = nice_step(f.y1 - f.y0);
  std::ostringstream labels;
  for (double x = std::ceil(f.x0 / sx) * sx; x <= f.x1 + 1e-9; x += sx) {
    o << "<line x1=\"" << f.X(x) << "\" y1=\"" << f.mt << "\" x2=\"" << f.X(x) << "\" y2=\""
      << f.H - f.mb << "\"/>\n";
    labels << "<text x=\"" << f.X(x) << "\" y=\"" << f.H - f.mb + 14 << "\" text-anchor=\"middle\">"
           << (std::fabs(x) < 1e-9 ? 0 : x) << "</text>\n";
  }
  for (double y = std::ceil(f.y0 / sy) * sy; y <= f.y1 + 1e-9; y += sy) {
    o << "<line x1=\"" << f.ml << "\" y1=\"" << f.Y(y) << "\" x2=\"" << f.W - f.mr << "\" y2=\""
      << f.Y(y) << "\"/>\n";
    labels << "<text x=\"" << f.ml - 4 << "\" y=\"" << f.Y(y) + 4 << "\" text-anchor=\"end\">"
           << (std::fabs(y) < 1e-9 ? 0 : y) << "</text>\n";
  }
  o << "</g>\n<rect x=\"" << f.ml << "\" y=\"" << f.mt << "\" width=\"" << f.pw() << "\" height=\""
    << f.ph() << "\" fill=\"none\" stroke=\"#333\"/>\n"
    << labels.str() << "<text x=\"" << f.ml + f.pw() / 2 << "\" y=\"" << f.H - 8
    << "\" text-anchor=\"middle\">" << xml_escape(xlabel) << "</text>\n"
    << "<text transform=\"translate(14," << f.mt + f.ph() / 2
    << ") rotate(-90)\" text-anchor=\"middle\">" << xml_escape(ylabel) << "</text>\n";
  return o.str();
}

// Polyline through finite points, split at NaNs, decimated to ~max_points.
std::string polyline(const Frame& f, const std::vector<double>& xs, const std::vector<double>& ys,
                     const std::string& colour, double width, const std::string& dash = "",
                     size_t max_points = 1500) {
  std::ostringstream o;
  size_t n = std::min(xs.size(), ys.size());
  size_t stride = std::max<size_t>(1, n / max_points);
  std::string pts;
  auto flush = [&] {
    if (!pts.empty())
      o << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"" << width << "\""
        << (dash.empty() ? "" : " stroke-dasharray=\"" + dash + "\"") << " points=\"" << pts
        << "\"/>\n";
    pts.clear();
  };
  char b[48];
  for (size_t i = 0; i < n; i += (i + stride < n || i == n - 1) ? stride : (n - 1 - i)) {
    if (!std::isfinite(xs[i]) || !std::isfinite(ys[i])) {
      flush();
    } else {
      std::snprintf(b, sizeof b, "%.1f,%.1f ", f.X(xs[i]), f.Y(ys[i]));
      pts += b;
    }
    if (i == n - 1) break;
  }
  flush();
  return o.str();
}

std::string legend(const Frame& f, const std::vector<std::pair<std::string, std::string>>& items,
                   const std::vector<std::string>& dashes = {}) {
  std::ostringstream o;
  double x = f.ml + 8, y = f.mt + 14;
  size_t longest = 0;
  for (const auto& it : items) longest = std::max(longest, it.first.size());
  // A translucent box keeps the legend readable over the data.
  o << "<rect x=\"" << x - 4 << "\" y=\"" << y - 12 << "\" width=\"" << 34 + 6.2 * double(longest)
    << "\" height=\"" << 14 * items.size() + 4 << "\" fill=\"white\" fill-opacity=\"0.8\"/>\n";
  for (size_t i = 0; i < items.size(); ++i) {
    std::string dash = i < dashes.size() ? dashes[i] : "";
    o << "<line x1=\"" << x << "\" y1=\"" << y - 4 << "\" x2=\"" << x + 22 << "\" y2=\"" << y - 4
      << "\" stroke=\"" << items[i].second << "\" stroke-width=\"2\""
      << (dash.empty() ? "" : " stroke-dasharray=\"" + dash + "\"") << "/>"
      << "<text x=\"" << x + 26 << "\" y=\"" << y << "\">" << xml_escape(items[i].first)
      << "</text>\n";
    y += 14;
  }
  return o.str();
}

// The own ship, or else the first vessel, whose view the report draws.
const Trajectory* own_of(const std::vector<Trajectory>& t) {
  if (const Trajectory* own = find_own_ship(t)) return own;
  return t.empty() ? nullptr : &t.front();
}

std::string active_shading(const Frame& f, const std::vector<ColavSample>& c) {
  std::ostringstream o;
  for (size_t i = 0; i < c.size(); ++i) {
    if (!c[i].active) continue;
    size_t j = i;
    while (j + 1 < c.size() && c[j + 1].active) ++j;
    double t0 = std::max(f.x0, c[i].t_s),
           t1 = std::min(f.x1, j + 1 < c.size() ? c[j + 1].t_s : c[j].t_s);
    if (t1 > t0)
      o << "<rect x=\"" << f.X(t0) << "\" y=\"" << f.mt << "\" width=\"" << f.X(t1) - f.X(t0)
        << "\" height=\"" << f.ph() << "\" fill=\"#fff3c4\"/>\n";
    i = j;
  }
  return o.str();
}

std::string no_data(double w, double h, const std::string& title, const std::string& why) {
  return open_svg(w, h, title) + "<text x=\"" + f1(w / 2) + "\" y=\"" + f1(h / 2) +
         "\" text-anchor=\"middle\" fill=\"#888\">" + xml_escape(why) + "</text>\n</svg>\n";
}

}  // namespace

std::string trajectory_svg(const RunRecording& rec, const RunMetrics& m, const std::string& title) {
  auto trs = trajectories(rec.frames, rec.vessels);
  const Trajectory* own = own_of(trs);
  if (!own) return no_data(640, 640, title, "no ground truth");
  Frame f(640, 640);
  double e0 = 1e300, e1 = -1e300, n0 = 1e300, n1 = -1e300;
  auto grow = [&](double n, double e) {
    if (!std::isfinite(n) || !std::isfinite(e)) return;
    e0 = std::min(e0, e), e1 = std::max(e1, e), n0 = std::min(n0, n), n1 = std::max(n1, n);
  };
  for (const auto& t : trs)
    for (const auto& s : t.states) grow(s.north_m, s.east_m);
  double pad = m.d_safe_m * 1.2;
  f.fit(e0 - pad, e1 + pad, n0 - pad, n1 + pad);
  f.equalise();
  std::ostringstream o;
  o << open_svg(f.W, f.H, title) << axes(f, "east [m]", "north [m]");
  // Land (grey, clipped to the plot area) under everything else.
  bool clip_open = false;
  for (const auto& poly : rec.land) {
    double a0 = 1e300, a1 = -1e300, b0 = 1e300, b1 = -1e300;
    for (const auto& v : poly.vertices)
      a0 = std::min(a0, v[1]), a1 = std::max(a1, v[1]), b0 = std::min(b0, v[0]),
      b1 = std::max(b1, v[0]);
    if (a1 < f.x0 || a0 > f.x1 || b1 < f.y0 || b0 > f.y1) continue;
    if (!clip_open) {
      o << "<clipPath id=\"land-clip\"><rect x=\"" << f1(f.ml) << "\" y=\"" << f1(f.mt)
        << "\" width=\"" << f1(f.pw()) << "\" height=\"" << f1(f.ph())
        << "\"/></clipPath>\n<g clip-path=\"url(#land-clip)\" fill=\"#d9d9d9\" stroke=\"#999\" "
           "stroke-width=\"0.5\" fill-rule=\"evenodd\">\n";
      clip_open = true;
    }
    o << "<polygon points=\"";
    for (const auto& v : poly.vertices) o << f1(f.X(v[1])) << "," << f1(f.Y(v[0])) << " ";
    o << "\"/>\n";
  }
  if (clip_open) o << "</g>\n";
  // Tracker tracks under the true paths, dashed grey with their ids.
  std::map<uint64_t, std::pair<std::vector<double>, std::vector<double>>> tracks;
  // Only confirmed scans: preliminary tracks are the tracker's hypotheses,
  // terminated ones repeat their last position.
  for (const auto& p : rec.tracks) {
    if (p.status != 1) continue;
    tracks[p.id].first.push_back(p.east_m);
    tracks[p.id].second.push_back(p.north_m);
  }
  for (const auto& [id, xy] : tracks) {
    o << polyline(f, xy.first, xy.second, "#555", 1, "4,3");
    // Labels only for tracks that lived a while, or short clutter tracks
    // bury the picture in numbers.
    if (xy.first.size() >= 10)
      o << "<text x=\"" << f1(f.X(xy.first.back()) + 4) << "\" y=\""
        << f1(f.Y(xy.second.back()) - 4) << "\" fill=\"#555\" font-size=\"10\">T" << id
        << "</text>\n";
  }
  std::vector<std::pair<std::string, std::string>> leg;
  size_t k = 0;
  for (const auto& t : trs) {
    std::vector<double> xs, ys;
    for (const auto& s : t.states) xs.push_back(s.east_m), ys.push_back(s.north_m);
    std::string col = (&t == own) ? kOwn : kPalette[k++ % 8];
    o << polyline(f, xs, ys, col, &t == own ? 2.0 : 1.5);
    if (!xs.empty())
      o << "<circle cx=\"" << f1(f.X(xs[0])) << "\" cy=\"" << f1(f.Y(ys[0])) << "\" r=\"3\" fill=\""
        << col << "\"/>\n";
    leg.push_back({(&t == own ? "own ship: " : "") + t.info.name, col});
  }
  // Safety circle around the own ship at each obstacle's CPA, both positions marked.
  k = 0;
  for (const auto& t : trs) {
    if (&t == own) continue;
    std::string col = kPalette[k++ % 8];
    for (const auto& r : m.obstacles) {
      if (r.id != t.info.id) continue;
      const auto& so = own->states[nearest_sample(own->t_s, r.t_cpa_s)];
      const auto& sb = t.states[nearest_sample(t.t_s, r.t_cpa_s)];
      double rad = m.d_safe_m * f.pw() / (f.x1 - f.x0);
      bool right = f.X(sb.east_m) > f.ml + 0.6 * f.pw();  // keep the label inside the frame
      o << "<circle cx=\"" << f1(f.X(so.east_m)) << "\" cy=\"" << f1(f.Y(so.north_m)) << "\" r=\""
        << f1(rad) << "\" fill=\"none\" stroke=\"" << col
        << "\" stroke-dasharray=\"3,2\" stroke-width=\"1\"/>\n"
        << "<circle cx=\"" << f1(f.X(so.east_m)) << "\" cy=\"" << f1(f.Y(so.north_m))
        << "\" r=\"3\" fill=\"" << kOwn << "\"/>"
        << "<circle cx=\"" << f1(f.X(sb.east_m)) << "\" cy=\"" << f1(f.Y(sb.north_m))
        << "\" r=\"3\" fill=\"" << col << "\"/>\n"
        << "<text x=\"" << f1(f.X(sb.east_m) + (right ? -5 : 5)) << "\" y=\""
        << f1(f.Y(sb.north_m) + 12) << "\" text-anchor=\"" << (right ? "end" : "start")
        << "\" fill=\"" << col << "\">CPA " << f1(r.min_distance_m) << " m @ " << f1(r.t_cpa_s)
        << " s</text>\n";
    }
  }
  leg.push_back({"d_safe circle around own ship at CPA", "#999"});
  std::vector<std::string> dashes(leg.size(), "");
  dashes.back() = "3,2";
  if (!tracks.empty()) {
    leg.push_back({"tracker tracks (confirmed)", "#555"});
    dashes.push_back("4,3");
  }
  o << legend(f, leg, dashes) << "</svg>\n";
  return o.str();
}

namespace {

struct Series {
  std::vector<double> t, v;
};

// The three curves of a course or speed plot.
struct RefSeries {
  Series desired, commanded, measured;
};

RefSeries reference_series(const RunRecording& rec, bool course) {
  RefSeries s;
  for (const auto& g : rec.guidance) {
    s.desired.t.push_back(g.t_s);
    s.desired.v.push_back(course ? g.course_rad : g.speed_mps);
  }
  std::vector<double> gt;
  for (const auto& g : rec.guidance) gt.push_back(g.t_s);
  for (const auto& c : rec.colav) {
    double v;
    if (c.mode == 1) {
      v = course ? c.course_ref_rad : c.speed_ref_mps;
    } else {
      if (rec.guidance.empty()) continue;
      const auto& g = rec.guidance[nearest_sample(gt, c.t_s)];
      v = course ? g.course_rad + c.course_offset_rad : g.speed_mps * c.speed_factor;
    }
    s.commanded.t.push_back(c.t_s);
    s.commanded.v.push_back(v);
  }
  auto trs = trajectories(rec.frames, rec.vessels);
  if (const Trajectory* own = own_of(trs))
    for (size_t i = 0; i < own->t_s.size(); ++i) {
      s.measured.t.push_back(own->t_s[i]);
      s.measured.v.push_back(course ? own->states[i].course_rad : own->states[i].speed_mps);
    }
  return s;
}

// Step-shaped copy of a piecewise-constant command (held until the next one).
Series steps(const Series& s) {
  Series o;
  for (size_t i = 0; i < s.t.size(); ++i) {
    if (i) {
      o.t.push_back(s.t[i]);
      o.v.push_back(s.v[i - 1]);
    }
    o.t.push_back(s.t[i]);
    o.v.push_back(s.v[i]);
  }
  return o;
}

std::string time_plot(const RunRecording& rec, const std::string& title, bool course) {
  RefSeries s = reference_series(rec, course);
  if (s.measured.t.empty()) return no_data(760, 340, title, "no ground truth");
  if (course) {
    // Degrees around the mean measured course so that no curve jumps at +-180.
    double sc = 0, cc = 0;
    for (double v : s.measured.v)
      if (std::isfinite(v)) sc += std::sin(v), cc += std::cos(v);
    double ref = std::atan2(sc, cc);
    for (Series* x : {&s.desired, &s.commanded, &s.measured})
      for (double& v : x->v) v = (ref + wrap_pi(v - ref)) / kDeg;
  }
  Series cmd = steps(s.commanded);
  double t0 = 1e300, t1 = -1e300, v0 = 1e300, v1 = -1e300;
  for (const Series* x : {&s.desired, &cmd, &s.measured})
    for (size_t i = 0; i < x->t.size(); ++i) {
      if (!std::isfinite(x->v[i])) continue;
      t0 = std::min(t0, x->t[i]), t1 = std::max(t1, x->t[i]);
      v0 = std::min(v0, x->v[i]), v1 = std::max(v1, x->v[i]);
    }
  double pad = std::max(course ? 5.0 : 0.5, 0.08 * (v1 - v0));
  Frame f(760, 340);
  f.fit(t0, t1, course ? v0 - pad : std::max(0.0, v0 - pad), v1 + pad);
  std::ostringstream o;
  o << open_svg(f.W, f.H, title) << active_shading(f, rec.colav)
    << axes(f, "time [s]", course ? "course [deg]" : "speed [m/s]")
    << polyline(f, s.desired.t, s.desired.v, "#2ca02c", 1.5, "6,3")
    << polyline(f, cmd.t, cmd.v, "#d62728", 1.5)
    << polyline(f, s.measured.t, s.measured.v, kOwn, 1.5)
    << legend(f,
              {{course ? "desired chi_d (guidance)" : "desired u_d (guidance)", "#2ca02c"},
               {course ? "commanded chi_d + chi_m (SB-MPC)" : "commanded u_d * u_m (SB-MPC)",
                "#d62728"},
               {course ? "measured course over ground" : "measured speed over ground", kOwn},
               {"SB-MPC active", "#fff3c4"}},
              {"6,3", "", "", ""})
    << "</svg>\n";
  return o.str();
}

// Viridis-like ramp, 0 -> dark blue/purple, 1 -> yellow.
std::string ramp(double x) {
  static const double c[5][3] = {
      {68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  x = std::min(1.0, std::max(0.0, std::isfinite(x) ? x : 1.0)) * 4;
  int i = std::min(3, int(x));
  double u = x - i;
  char b[16];
  std::snprintf(b, sizeof b, "#%02x%02x%02x", int(c[i][0] + u * (c[i + 1][0] - c[i][0])),
                int(c[i][1] + u * (c[i + 1][1] - c[i][1])),
                int(c[i][2] + u * (c[i + 1][2] - c[i][2])));
  return b;
}

}  // namespace

std::string course_svg(const RunRecording& rec, const std::string& title) {
  return time_plot(rec, title, true);
}
std::string speed_svg(const RunRecording& rec, const std::string& title) {
  return time_plot(rec, title, false);
}

std::string cost_heatmap_svg(const RunRecording& rec, const std::string& title) {
  if (rec.diagnostics.empty()) return "";
  // Rows: the union of candidate behaviours, keyed by rounded (factor, offset).
  std::map<std::pair<long, long>, size_t> rows;
  for (const auto& d : rec.diagnostics)
    for (size_t b = 0; b < d.total.size(); ++b)
      rows.emplace(std::make_pair(-std::lround(d.speed_factor[b] * 1000),
                                  std::lround(d.course_offset_rad[b] / kDeg * 10)),
                   0);
  if (rows.empty()) return "";
  size_t r = 0;
  for (auto& [k, idx] : rows) idx = r++;
  // At most ~400 columns; a decision is held until the next one.
  size_t n = rec.diagnostics.size(), stride = std::max<size_t>(1, n / 400);
  double cell_h = std::max(4.0, std::min(16.0, 420.0 / double(rows.size())));
  Frame f(760, 0);
  f.ml = 110;
  f.H = f.mt + f.mb + cell_h * double(rows.size());
  f.fit(rec.diagnostics.front().t_s, rec.diagnostics.back().t_s, 0, double(rows.size()));
  std::ostringstream o;
  o << open_svg(f.W, f.H + 18, title);
  // Cells are collected per row and neighbours of equal (quantised) colour
  // merged, which keeps a 1000 s run's map in tens of kilobytes.
  struct Cell {
    double x0, x1;
    std::string fill;
    double y = 0;  // chosen markers only
  };
  std::vector<std::vector<Cell>> cells(rows.size());
  std::vector<Cell> chosen;
  for (size_t i = 0; i < n; i += stride) {
    const auto& d = rec.diagnostics[i];
    double t_next = i + stride < n ? rec.diagnostics[i + stride].t_s : d.t_s + 1;
    double x0 = f.X(d.t_s), x1 = std::max(x0 + 1.0, f.X(std::min(f.x1, t_next)));
    // Per decision, log(1 + cost) scaled between that decision's best and worst,
    // so the ranking at every time is visible whatever the cost magnitude.
    double lo = 1e300, hi = -1e300;
    for (double c : d.total)
      if (std::isfinite(c))
        lo = std::min(lo, std::log1p(std::max(0.0, c))),
        hi = std::max(hi, std::log1p(std::max(0.0, c)));
    for (size_t b = 0; b < d.total.size(); ++b) {
      size_t row = rows[{-std::lround(d.speed_factor[b] * 1000),
                         std::lround(d.course_offset_rad[b] / kDeg * 10)}];
      double v = std::log1p(std::max(0.0, d.total[b]));
      double u = (hi > lo && std::isfinite(v)) ? (v - lo) / (hi - lo) : 0.0;
      if (std::isfinite(v)) u = std::round(u * 24) / 24;
      std::string fill = ramp(std::isfinite(v) ? u : 1.0);
      auto& line = cells[row];
      if (!line.empty() && line.back().fill == fill && std::fabs(line.back().x1 - x0) < 0.6)
        line.back().x1 = x1;
      else
        line.push_back({x0, x1, fill});
      if (int(b) == d.chosen) {
        double y = f.mt + cell_h * double(row);
        if (!chosen.empty() && std::fabs(chosen.back().x1 - x0) < 0.6 && chosen.back().y == y)
          chosen.back().x1 = x1;
        else
          chosen.push_back({x0, x1, "white", y});
      }
    }
  }
  for (size_t row = 0; row < cells.size(); ++row) {
    double y = f.mt + cell_h * double(row);
    for (const auto& c : cells[row])
      o << "<rect x=\"" << f1(c.x0) << "\" y=\"" << f1(y) << "\" width=\"" << f1(c.x1 - c.x0 + 0.3)
        << "\" height=\"" << f1(cell_h) << "\" fill=\"" << c.fill << "\"/>";
    o << "\n";
  }
  for (const auto& c : chosen)
    o << "<rect x=\"" << f1(c.x0) << "\" y=\"" << f1(c.y + cell_h * 0.3) << "\" width=\""
      << f1(c.x1 - c.x0) << "\" height=\"" << f1(cell_h * 0.4) << "\" fill=\"white\"/>\n";
  for (const auto& [k, row] : rows) {
    char b[48];
    std::snprintf(b, sizeof b, "%+.0f deg, x%.2f", double(k.second) / 10,
                  std::fabs(double(k.first)) / 1000);
    o << "<text x=\"" << f.ml - 4 << "\" y=\"" << f1(f.mt + cell_h * (double(row) + 0.5) + 3.5)
      << "\" text-anchor=\"end\" font-size=\"" << std::min(10.0, cell_h) << "\">" << b
      << "</text>\n";
  }
  double sx = nice_step(f.x1 - f.x0);
  for (double x = std::ceil(f.x0 / sx) * sx; x <= f.x1 + 1e-9; x += sx)
    o << "<text x=\"" << f1(f.X(x)) << "\" y=\"" << f1(f.H - f.mb + 14)
      << "\" text-anchor=\"middle\">" << x << "</text>\n";
  o << "<text x=\"" << f.ml + f.pw() / 2 << "\" y=\"" << f1(f.H - 14)
    << "\" text-anchor=\"middle\">time [s]; colour: log(1 + H) per decision, dark = cheapest; "
       "white bar = chosen</text>\n";
  for (int i = 0; i <= 20; ++i)
    o << "<rect x=\"" << f.ml + i * 8 << "\" y=\"" << f1(f.H)
      << "\" width=\"8\" height=\"8\" fill=\"" << ramp(i / 20.0) << "\"/>";
  o << "<text x=\"" << f.ml + 176 << "\" y=\"" << f1(f.H + 8) << "\">low ... high cost</text>\n";
  o << "</svg>\n";
  return o.str();
}

std::vector<std::string> plot_files(const std::string& run_name) {
  return {"plots/" + run_name + "_trajectory.svg", "plots/" + run_name + "_course.svg",
          "plots/" + run_name + "_speed.svg", "plots/" + run_name + "_cost.svg"};
}

std::vector<std::string> write_run_plots(const std::string& out_dir, const std::string& run_name,
                                         const RunRecording& rec, const RunMetrics& m, bool png) {
  fs::create_directories(fs::path(out_dir) / "plots");
  auto names = plot_files(run_name);
  std::vector<std::string> svgs = {
      trajectory_svg(rec, m, run_name + ": trajectories"), course_svg(rec, run_name + ": course"),
      speed_svg(rec, run_name + ": speed"),
      cost_heatmap_svg(rec, run_name + ": SB-MPC cost of each behaviour")};
  std::vector<std::string> written;
  for (size_t i = 0; i < names.size(); ++i) {
    fs::path p = fs::path(out_dir) / names[i];
    fs::path pp = fs::path(p).replace_extension(".png");
    if (svgs[i].empty()) {
      fs::remove(p);
      fs::remove(pp);
      continue;
    }
    {
      std::ofstream f(p);
      f << svgs[i];
      if (!f) throw std::runtime_error("cannot write " + p.string());
    }
    written.push_back(names[i]);
    if (png && png_available()) {
      svg_to_png(svgs[i], pp.string());
      written.push_back(fs::path(names[i]).replace_extension(".png").string());
    }
  }
  return written;
}

namespace {

std::string cell(const Json* v, int digits = 1) {
  if (!v || v->is_null()) return "&ndash;";
  if (v->is_bool()) return v->boolean() ? "yes" : "no";
  if (v->is_string()) return xml_escape(v->str());
  if (v->is_number()) {
    char b[32];
    std::snprintf(b, sizeof b, "%.*f", digits, v->number());
    return b;
  }
  return "";
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  if (!f) return "";
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

}  // namespace

void write_report(const std::string& out_dir, const Json& summary, const std::string& title,
                  const std::string& file_name, const Json* campaign) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>"
    << xml_escape(title) << "</title>\n<style>\n"
    << "body{font-family:Helvetica,Arial,sans-serif;margin:20px;color:#222}"
       "table{border-collapse:collapse;font-size:12px;margin:8px 0}"
       "th,td{border:1px solid #ccc;padding:3px 6px;text-align:right}"
       "th{background:#f0f0f0}td.l{text-align:left}tr.bad td{background:#fdd}"
       "section{border-top:2px solid #ddd;margin-top:24px;padding-top:8px}"
       ".plots svg{margin:4px;border:1px solid #eee;max-width:100%;height:auto}"
       ".small{font-size:11px;color:#666}\n"
    << "</style></head><body>\n<h1 id=\"top\">" << xml_escape(title) << "</h1>\n";
  const auto& runs = summary.items();
  int collisions = 0, failed = 0, groundings = 0;
  double score_sum = 0;
  int score_n = 0;
  for (const auto& r : runs) {
    if (const Json* c = r.find("collision"); c && c->is_bool() && c->boolean()) ++collisions;
    if (const Json* g = r.find("grounding"); g && g->is_bool() && g->boolean()) ++groundings;
    if (r.num_or("exit_code", 0) != 0 || (r.find("error") && !r.find("error")->is_null())) ++failed;
    if (const Json* s = r.find("colregs_score"); s && s->is_number())
      score_sum += s->number(), ++score_n;
  }
  Json mean_score = score_n ? Json(score_sum / score_n) : Json();
  h << "<p>" << runs.size() << " runs, " << collisions << " with hull contact, " << groundings
    << " grounded, " << failed << " failed; mean COLREGs score " << cell(&mean_score, 3)
    << ". Distances in metres, times in seconds, angles in degrees. Formulas: "
       "plugins/eval/README.md.</p>\n";
  if (campaign) h << campaign_html(*campaign);
  h << "<table><tr><th>run</th><th>collision</th><th>grounding</th><th>min d to land</th><th>min "
       "d</th><th>d/d_safe</th><th>1st man. t</th>"
       "<th>side</th><th>range at man.</th><th>clear</th><th>COLREGs</th><th>R13</th><th>R14</th>"
       "<th>R15</th><th>R16</th><th>R17</th><th>path dev.</th><th>time lost</th><th>switches</th>"
       "<th>reversals</th><th>exit</th></tr>\n";
  for (const auto& r : runs) {
    std::string name = r.find("name") ? r.find("name")->str() : "?";
    bool bad =
        (r.find("collision") && r.find("collision")->is_bool() && r.find("collision")->boolean()) ||
        (r.find("grounding") && r.find("grounding")->is_bool() && r.find("grounding")->boolean()) ||
        r.num_or("exit_code", 0) != 0;
    const Json* rs = r.find("rule_scores");
    auto rule = [&](const char* k) { return cell(rs ? rs->find(k) : nullptr, 2); };
    h << "<tr" << (bad ? " class=\"bad\"" : "") << "><td class=\"l\"><a href=\"#run-"
      << xml_escape(name) << "\">" << xml_escape(name) << "</a></td><td>"
      << cell(r.find("collision")) << "</td><td>" << cell(r.find("grounding")) << "</td><td>"
      << cell(r.find("min_distance_to_land_m")) << "</td><td>" << cell(r.find("min_distance_m"))
      << "</td><td>" << cell(r.find("min_distance_ratio"), 2) << "</td><td>"
      << cell(r.find("first_manoeuvre_time_s")) << "</td><td>"
      << cell(r.find("first_manoeuvre_side")) << "</td><td>"
      << cell(r.find("range_at_first_manoeuvre_m"), 0) << "</td><td>"
      << cell(r.find("manoeuvre_clear")) << "</td><td>" << cell(r.find("colregs_score"), 2)
      << "</td><td>" << rule("13") << "</td><td>" << rule("14") << "</td><td>" << rule("15")
      << "</td><td>" << rule("16") << "</td><td>" << rule("17") << "</td><td>"
      << cell(r.find("path_deviation_m")) << "</td><td>" << cell(r.find("time_lost_s"))
      << "</td><td>" << cell(r.find("decisions_switched"), 0) << "</td><td>"
      << cell(r.find("side_reversals"), 0) << "</td><td>" << cell(r.find("exit_code"), 0)
      << "</td></tr>\n";
  }
  h << "</table>\n";
  for (const auto& r : runs) {
    std::string name = r.find("name") ? r.find("name")->str() : "?";
    h << "<section id=\"run-" << xml_escape(name) << "\"><h2>" << xml_escape(name) << "</h2>\n"
      << "<p class=\"small\">scenario " << cell(r.find("scenario")) << ", seed "
      << cell(r.find("seed"), 0) << ", graph " << cell(r.find("graph"))
      << " &middot; <a href=\"runs/" << xml_escape(name) << ".json\">run JSON</a> &middot; ";
    if (const Json* rec = r.find("recording");
        rec && rec->is_string() && fs::exists(fs::path(out_dir) / rec->str()))
      h << "<a href=\"" << xml_escape(rec->str()) << "\">recording</a> &middot; ";
    h << "<a href=\"#top\">top</a></p>\n";
    if (const Json* t = r.find("tracking"); t && t->is_object())
      h << "<p class=\"small\">tracking (radar chain): position RMSE "
        << cell(t->find("position_rmse_m")) << " m, coverage " << cell(t->find("coverage"), 2)
        << ", confirmed tracks " << cell(t->find("confirmed_tracks"), 0) << ", false tracks "
        << cell(t->find("false_tracks"), 0) << ", id switches " << cell(t->find("id_switches"), 0)
        << "</p>\n";
    if (const Json* e = r.find("error"); e && e->is_string())
      h << "<p><b>analysis failed:</b> " << xml_escape(e->str()) << "</p>\n";
    if (const Json* obs = r.find("obstacles"); obs && obs->is_array() && !obs->items().empty()) {
      h << "<table><tr><th>obstacle</th><th>situation</th><th>min d</th><th>t CPA</th>"
           "<th>collision</th><th>range at man.</th><th>alpha CPA</th><th>beta CPA</th>"
           "<th>s_safety</th><th>p_delay</th><th>p_na</th><th>s13</th><th>s14</th><th>s15</th>"
           "<th>s16</th><th>s17</th><th>score</th></tr>\n";
      for (const auto& o : obs->items())
        h << "<tr><td class=\"l\">" << cell(o.find("id"), 0) << " " << cell(o.find("name"))
          << "</td><td class=\"l\">" << cell(o.find("situation")) << "</td><td>"
          << cell(o.find("min_distance_m")) << "</td><td>" << cell(o.find("t_cpa_s")) << "</td><td>"
          << cell(o.find("collision")) << "</td><td>" << cell(o.find("range_at_manoeuvre_m"), 0)
          << "</td><td>" << cell(o.find("alpha_cpa_deg"), 0) << "</td><td>"
          << cell(o.find("beta_cpa_deg"), 0) << "</td><td>" << cell(o.find("s_safety"), 2)
          << "</td><td>" << cell(o.find("p_delay"), 2) << "</td><td>" << cell(o.find("p_na"), 2)
          << "</td><td>" << cell(o.find("s13"), 2) << "</td><td>" << cell(o.find("s14"), 2)
          << "</td><td>" << cell(o.find("s15"), 2) << "</td><td>" << cell(o.find("s16"), 2)
          << "</td><td>" << cell(o.find("s17"), 2) << "</td><td>" << cell(o.find("score"), 2)
          << "</td></tr>\n";
      h << "</table>\n";
    }
    h << "<div class=\"plots\">\n";
    for (const auto& p : plot_files(name)) {
      std::string svg = slurp(fs::path(out_dir) / p);
      if (svg.empty()) continue;
      h << "<figure style=\"display:inline-block;margin:0\">" << svg
        << "<figcaption class=\"small\"><a href=\"" << xml_escape(p) << "\">" << xml_escape(p)
        << "</a>";
      const std::string png = fs::path(p).replace_extension(".png").string();
      if (fs::exists(fs::path(out_dir) / png))
        h << " &middot; <a href=\"" << xml_escape(png) << "\">PNG</a>";
      h << "</figcaption></figure>\n";
    }
    h << "</div></section>\n";
  }
  h << "</body></html>\n";
  fs::path out = fs::path(out_dir) / file_name;
  std::ofstream f(out);
  f << h.str();
  if (!f) throw std::runtime_error("cannot write " + out.string());
}

}  // namespace pelorus::eval
