// IMO MSC.192(79) / IEC 62388 target-tracking accuracy benchmark for the IPDA core with the
// plot-level Simrad 4G model (plugins/radar_simrad PlotSimulator). For each of the four
// standard scenarios and many seeds it runs the tracker, takes the target's confirmed track
// 1 min and 3 min after confirmation ("steady tracking"), and prints the 95th percentile of
// the absolute errors of relative course/speed, CPA, TCPA (and true course/speed at 3 min)
// beside the standard's 3-minute limits. A tool, not a test: it is a long sweep.
//
// usage: ipda_imo_accuracy [--params FILE] [--seeds N] [--sigma-range M] [--sigma-bearing DEG]
//                          [--pd P] [--set name=value]...
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <string>
#include <vector>

#include "sim_harness.hpp"

using namespace pelorus::ipda;
using sim::Mover;

namespace {

constexpr double kKn = 1852.0 / 3600.0;
constexpr double kNm = 1852.0;
constexpr double kDeg = std::numbers::pi / 180.0;

struct ImoScenario {
  const char* name;
  double own_kn;
  double range_nm, bearing_deg;         // target position relative to own ship
  double rel_course_deg, rel_speed_kn;  // target motion relative to own ship
};

// Own ship steers 000 in all four (IEC 62388 Annex, target tracking scenarios).
const ImoScenario kScenarios[] = {
    {"1: own 10 kn, target 8 NM ahead, rel 180/20 kn", 10, 8, 0, 180, 20},
    {"2: own 10 kn, crossing 1 NM ahead, rel 090/10 kn", 10, 1, 0, 90, 10},
    {"3: own 5 kn, target 8 NM at 045, rel 225/20 kn", 5, 8, 45, 225, 20},
    {"4: own 25 kn, target 8 NM at 045, rel 225/20 kn", 25, 8, 45, 225, 20},
};

struct Errors {
  std::vector<double> rel_course, rel_speed, cpa, tcpa, course, speed;
};

double wrap_deg(double a) {
  a = std::fmod(a + 540.0, 360.0);
  return a - 180.0;
}

double p95(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(std::ceil(0.95 * static_cast<double>(v.size()))) - 1];
}

// CPA (m) and TCPA (s) of relative position p and relative velocity v.
void cpa_tcpa(double pn, double pe, double vn, double ve, double* cpa, double* tcpa) {
  const double v2 = vn * vn + ve * ve;
  *tcpa = v2 > 1e-9 ? -(pn * vn + pe * ve) / v2 : 0.0;
  *cpa = std::hypot(pn + vn * *tcpa, pe + ve * *tcpa);
}

void add_errors(const TrackEstimate& e, const Mover& own, const Mover& tgt, Errors* out,
                bool true_too) {
  const double rvn = e.x(1) - own.vn, rve = e.x(3) - own.ve;
  const double tvn = tgt.vn - own.vn, tve = tgt.ve - own.ve;
  out->rel_course.push_back(
      std::abs(wrap_deg((std::atan2(rve, rvn) - std::atan2(tve, tvn)) / kDeg)));
  out->rel_speed.push_back(std::abs(std::hypot(rvn, rve) - std::hypot(tvn, tve)) / kKn);
  double c_est, t_est, c_true, t_true;
  cpa_tcpa(e.x(0) - own.north, e.x(2) - own.east, rvn, rve, &c_est, &t_est);
  cpa_tcpa(tgt.north - own.north, tgt.east - own.east, tvn, tve, &c_true, &t_true);
  out->cpa.push_back(std::abs(c_est - c_true) / kNm);
  out->tcpa.push_back(std::abs(t_est - t_true) / 60.0);
  if (true_too) {
    out->course.push_back(
        std::abs(wrap_deg((std::atan2(e.x(3), e.x(1)) - std::atan2(tgt.ve, tgt.vn)) / kDeg)));
    out->speed.push_back(std::abs(std::hypot(e.x(1), e.x(3)) - std::hypot(tgt.vn, tgt.ve)) / kKn);
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::string params_file = IPDA_SIM_CONFIG;
  int seeds = 200;
  double sr = 20.0, sb = 2.3, pd = 0.9;
  std::vector<std::string> sets;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "missing value after %s\n", a.c_str());
        std::exit(1);
      }
      return argv[++i];
    };
    if (a == "--params")
      params_file = next();
    else if (a == "--seeds")
      seeds = std::atoi(next().c_str());
    else if (a == "--sigma-range")
      sr = std::atof(next().c_str());
    else if (a == "--sigma-bearing")
      sb = std::atof(next().c_str());
    else if (a == "--pd")
      pd = std::atof(next().c_str());
    else if (a == "--set")
      sets.push_back(next());
    else {
      std::fprintf(stderr, "unknown argument %s\n", a.c_str());
      return 1;
    }
  }
  EvalConfig cfg;
  std::string err;
  if (!load_eval_config(params_file, true, &cfg, &err)) {
    std::fprintf(stderr, "%s\n", err.c_str());
    return 1;
  }
  // The tracker is told the radar's real noise (the committed set keeps Table II's 20 m /
  // 2.3 deg; with other sensor noise the filter must know it).
  sets.insert(sets.begin(), "sigma_bearing_deg=" + std::to_string(sb));
  sets.insert(sets.begin(), "sigma_range_m=" + std::to_string(sr));
  for (const auto& s : sets) {
    if (!apply_tracker_override(s, true, &cfg, &err)) {
      std::fprintf(stderr, "%s\n", err.c_str());
      return 1;
    }
  }
  std::printf(
      "IPDA + plot-level 4G model: sigma_r %.1f m, sigma_b %.2f deg, P_D %.2f, %d seeds, "
      "params %s\n",
      sr, sb, pd, seeds, params_file.c_str());
  std::printf("95th percentile |error| (limit after 3 min in brackets)\n");
  std::printf("%-50s %5s %12s %12s %12s %12s %12s %12s %6s %8s\n", "scenario", "after",
              "relcrs deg", "relspd kn", "CPA NM", "TCPA min", "course deg", "speed kn", "lost",
              "conf s");
  for (const ImoScenario& sc : kScenarios) {
    Errors e1, e3;
    int lost = 0;
    double confirm_sum = 0;
    for (int s = 1; s <= seeds; ++s) {
      Mover own{0, 0, sc.own_kn * kKn, 0, 10, 4};
      Mover tgt;
      tgt.north = sc.range_nm * kNm * std::cos(sc.bearing_deg * kDeg);
      tgt.east = sc.range_nm * kNm * std::sin(sc.bearing_deg * kDeg);
      tgt.vn = own.vn + sc.rel_speed_kn * kKn * std::cos(sc.rel_course_deg * kDeg);
      tgt.ve = own.ve + sc.rel_speed_kn * kKn * std::sin(sc.rel_course_deg * kDeg);
      pelorus::radar_simrad::PlotSimConfig rc;
      rc.seed = static_cast<uint64_t>(s);
      rc.p_d = pd;
      rc.sigma_range_m = sr;
      rc.sigma_bearing_rad = sb * kDeg;
      rc.max_range_m = 12 * kNm;  // 12 NM range setting
      sim::Runner run(cfg.tracker, rc, own, {tgt});
      uint64_t id = 0;
      double t_conf = -1;
      bool done1 = false, ok = false;
      for (int k = 0; k < 400; ++k) {
        const ScanResult& r = run.step();
        const Mover o = run.own_now(), t = run.target_now(0);
        const double gate = 0.1 * std::hypot(t.north - o.north, t.east - o.east) + 200.0;
        const TrackEstimate* tr = sim::nearest(r.confirmed, t, gate);
        if (t_conf < 0) {
          if (tr) {
            id = tr->id;
            t_conf = run.now_s();
            confirm_sum += t_conf;
          }
          continue;
        }
        if (!tr || tr->id != id) break;  // lost or switched: counted below
        const double since = run.now_s() - t_conf;
        if (!done1 && since >= 60.0) {
          add_errors(*tr, o, t, &e1, false);
          done1 = true;
        }
        if (since >= 180.0) {
          add_errors(*tr, o, t, &e3, true);
          ok = true;
          break;
        }
      }
      if (!ok) ++lost;
    }
    const double conf_mean = confirm_sum / std::max(1, seeds);
    std::printf("%-50s %5s %12.2f %12.2f %12.3f %12.2f %12s %12s %6d %8.1f\n", sc.name, "1 min",
                p95(e1.rel_course), p95(e1.rel_speed), p95(e1.cpa), p95(e1.tcpa), "", "", lost,
                conf_mean);
    char c[32], sp[32];
    std::snprintf(c, sizeof c, "%.2f (5)", p95(e3.course));
    std::snprintf(sp, sizeof sp, "%.2f (0.5)", p95(e3.speed));
    char a[32], b[32], d[32], f[32];
    std::snprintf(a, sizeof a, "%.2f (3)", p95(e3.rel_course));
    std::snprintf(b, sizeof b, "%.2f (0.8)", p95(e3.rel_speed));
    std::snprintf(d, sizeof d, "%.3f (0.3)", p95(e3.cpa));
    std::snprintf(f, sizeof f, "%.2f (0.5)", p95(e3.tcpa));
    std::printf("%-50s %5s %12s %12s %12s %12s %12s %12s\n", "", "3 min", a, b, d, f, c, sp);
  }
  return 0;
}
