#include "fusion.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <tuple>

namespace pelorus::nmea_plugin {

namespace {

struct Predicted {
  const pel_ais_target_t* t;
  double n, e, vn, ve;
  bool has_velocity;
  double length;
};

}  // namespace

FusionResult fuse(const std::vector<pel_track_t>& radar, const std::vector<pel_ais_target_t>& ais,
                  int64_t stamp_ns, const FusionParams& p,
                  std::map<uint32_t, int64_t>& first_seen) {
  FusionResult out;
  std::vector<Predicted> pred;
  for (const auto& a : ais) {
    double age = static_cast<double>(stamp_ns - a.report_stamp_ns) * 1e-9;
    if (age > p.max_ais_age_s) continue;
    bool vel = (a.flags & PEL_AIS_HAS_SPEED) && (a.flags & PEL_AIS_HAS_COURSE);
    double vn = vel ? a.sog_mps * std::cos(a.cog_rad) : 0.0;
    double ve = vel ? a.sog_mps * std::sin(a.cog_rad) : 0.0;
    double dt = std::clamp(age, -p.max_prediction_s, p.max_prediction_s);
    double len = (a.flags & PEL_AIS_HAS_DIMENSIONS) ? a.to_bow_m + a.to_stern_m : 0.0;
    pred.push_back({&a, a.north_m + vn * dt, a.east_m + ve * dt, vn, ve, vel, len});
    if (!first_seen.count(a.mmsi)) first_seen[a.mmsi] = a.report_stamp_ns;
  }
  // Candidate pairs with their Mahalanobis distance.
  std::vector<std::tuple<double, size_t, size_t>> cand;
  const double r = p.ais_sigma_m * p.ais_sigma_m;
  for (size_t i = 0; i < radar.size(); ++i) {
    const pel_track_t& t = radar[i];
    if (t.status == PEL_TRACK_TERMINATED) continue;
    double s11 = t.cov[0] + r, s12 = t.cov[1], s21 = t.cov[4], s22 = t.cov[5] + r;
    double s_off = 0.5 * (s12 + s21);
    double det = s11 * s22 - s_off * s_off;
    if (!(det > 0) || !std::isfinite(det)) continue;
    for (size_t j = 0; j < pred.size(); ++j) {
      double dn = pred[j].n - t.state[0], de = pred[j].e - t.state[1];
      double d2 = (s22 * dn * dn - 2 * s_off * dn * de + s11 * de * de) / det;
      if (!(d2 <= p.gate_chi2)) continue;
      if (pred[j].has_velocity) {
        double dv = std::hypot(pred[j].vn - t.state[2], pred[j].ve - t.state[3]);
        if (dv > p.velocity_gate_mps) continue;
      }
      cand.emplace_back(d2, i, j);
    }
  }
  std::sort(cand.begin(), cand.end());
  std::vector<int> track_to_ais(radar.size(), -1);
  std::vector<bool> ais_used(pred.size(), false);
  for (const auto& [d2, i, j] : cand) {
    (void)d2;
    if (track_to_ais[i] >= 0 || ais_used[j]) continue;
    track_to_ais[i] = static_cast<int>(j);
    ais_used[j] = true;
  }
  out.tracks = radar;
  for (size_t i = 0; i < radar.size(); ++i) {
    if (track_to_ais[i] < 0) continue;
    const Predicted& a = pred[static_cast<size_t>(track_to_ais[i])];
    if (a.length > 0) out.tracks[i].length_m = a.length;
    out.associations[radar[i].id] = a.t->mmsi;
  }
  if (p.add_ais_only) {
    for (size_t j = 0; j < pred.size(); ++j) {
      if (ais_used[j]) continue;
      const Predicted& a = pred[j];
      pel_track_t t;
      std::memset(&t, 0, sizeof t);
      t.id = kAisTrackIdBase + a.t->mmsi;
      t.status = PEL_TRACK_CONFIRMED;
      t.state[0] = a.n;
      t.state[1] = a.e;
      t.state[2] = a.vn;
      t.state[3] = a.ve;
      double age = std::max(0.0, static_cast<double>(stamp_ns - a.t->report_stamp_ns) * 1e-9);
      // Position uncertainty grows with the prediction through the velocity error.
      double pv = p.ais_velocity_sigma_mps * p.ais_velocity_sigma_mps;
      double pp = r + pv * age * age;
      t.cov[0] = t.cov[5] = pp;
      t.cov[10] = t.cov[15] = a.has_velocity ? pv : 25.0;
      t.existence = 1.0;
      t.speed_mps = std::hypot(a.vn, a.ve);
      t.course_rad = std::atan2(a.ve, a.vn);
      t.first_stamp_ns = first_seen[a.t->mmsi];
      t.last_update_ns = a.t->report_stamp_ns;
      t.length_m = a.length;
      out.tracks.push_back(t);
    }
  }
  return out;
}

}  // namespace pelorus::nmea_plugin
