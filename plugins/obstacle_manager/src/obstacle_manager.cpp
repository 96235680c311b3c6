#include "pelorus/obstacle_manager/obstacle_manager.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace pelorus::obstacle_manager {
namespace {

using Mat4 = Eigen::Matrix<double, 4, 4, Eigen::RowMajor>;
using Vec4 = Eigen::Vector4d;

constexpr double kPi = 3.14159265358979323846;

double seconds(int64_t ns) {
  return static_cast<double>(ns) * 1e-9;
}

const char* source_name(Source s) {
  return s == Source::kTrack ? "track" : "truth";
}

std::string label(Source s, uint64_t id) {
  std::ostringstream o;
  o << source_name(s) << ' ' << id;
  return o.str();
}

void require(bool ok, const char* field, const char* what) {
  if (!ok)
    throw std::invalid_argument(std::string("obstacle_manager: parameter '") + field + "' " + what);
}

}  // namespace

double loss_factor(double t_lost_s, double sample_time_s, double q_l) {
  if (!(t_lost_s >= sample_time_s)) return 1.0;
  return sample_time_s / std::pow(t_lost_s, q_l);
}

void speed_course(double vn, double ve, double p_nn, double p_ne, double p_ee, double* speed,
                  double* course, double* sigma_speed, double* sigma_course) {
  const double u = std::hypot(vn, ve);
  *speed = u;
  *course = std::atan2(ve, vn);
  if (u < 1e-6) {
    // Course is undefined at rest; report the speed spread as the velocity spread
    // and the course as fully uncertain.
    *sigma_speed = std::sqrt(std::max(0.0, 0.5 * (p_nn + p_ee)));
    *sigma_course = kPi;
    return;
  }
  // d|v|/dv = v^T/|v|, d atan2(ve, vn)/dv = [-ve, vn]/|v|^2
  const double jn = vn / u, je = ve / u;
  const double var_u = jn * jn * p_nn + 2 * jn * je * p_ne + je * je * p_ee;
  const double cn = -ve / (u * u), ce = vn / (u * u);
  const double var_c = cn * cn * p_nn + 2 * cn * ce * p_ne + ce * ce * p_ee;
  *sigma_speed = std::sqrt(std::max(0.0, var_u));
  *sigma_course = std::min(kPi, std::sqrt(std::max(0.0, var_c)));
}

ObstacleManager::ObstacleManager(Config cfg, Logger log) : cfg_(cfg), log_(std::move(log)) {
  auto pos = [](double v) { return std::isfinite(v) && v > 0; };
  require(std::isfinite(cfg_.t_min_track_s) && cfg_.t_min_track_s >= 0, "t_min_track_s",
          "must be a finite number >= 0");
  require(std::isfinite(cfg_.t_lost_max_s) && cfg_.t_lost_max_s >= 0, "t_lost_max_s",
          "must be a finite number >= 0");
  require(pos(cfg_.sample_time_s), "sample_time_s", "must be > 0");
  require(std::isfinite(cfg_.q_l) && cfg_.q_l >= 1.0, "q_l", "must be >= 1 (paper eq. 4)");
  require(pos(cfg_.max_position_sigma_m), "max_position_sigma_m", "must be > 0");
  require(pos(cfg_.default_length_m), "default_length_m", "must be > 0");
  require(pos(cfg_.default_width_m), "default_width_m", "must be > 0");
  require(pos(cfg_.meas_sigma_pos_m), "meas_sigma_pos_m", "must be > 0");
  require(pos(cfg_.meas_sigma_vel_mps), "meas_sigma_vel_mps", "must be > 0");
  require(pos(cfg_.accel_sigma_mps2), "accel_sigma_mps2", "must be > 0");
  require(pos(cfg_.init_sigma_pos_m), "init_sigma_pos_m", "must be > 0");
  require(pos(cfg_.init_sigma_vel_mps), "init_sigma_vel_mps", "must be > 0");
  require(pos(cfg_.max_speed_mps), "max_speed_mps", "must be > 0");
  require(pos(cfg_.jump_gate_m), "jump_gate_m", "must be > 0");
  require(pos(cfg_.jump_gate_sigmas), "jump_gate_sigmas", "must be > 0");
  require(std::isfinite(cfg_.max_range_m) && cfg_.max_range_m >= 0, "max_range_m",
          "must be >= 0 (0 = off)");
}

void ObstacleManager::warn(const std::string& s) const {
  if (log_) log_(Severity::kWarn, s);
}
void ObstacleManager::info(const std::string& s) const {
  if (log_) log_(Severity::kInfo, s);
}

void ObstacleManager::set_own_position(double north_m, double east_m) {
  if (!std::isfinite(north_m) || !std::isfinite(east_m)) {
    warn("own position ignored: not finite");
    return;
  }
  have_own_ = true;
  own_n_ = north_m;
  own_e_ = east_m;
}

bool ObstacleManager::sane(const Measurement& m, std::string* why) const {
  const double vals[] = {m.north_m, m.east_m, m.v_north_mps, m.v_east_mps};
  for (double v : vals) {
    if (!std::isfinite(v)) {
      *why = "non-finite position or velocity";
      return false;
    }
  }
  const double u = std::hypot(m.v_north_mps, m.v_east_mps);
  if (u > cfg_.max_speed_mps) {
    std::ostringstream o;
    o << "speed " << u << " m/s above max_speed_mps " << cfg_.max_speed_mps;
    *why = o.str();
    return false;
  }
  return true;
}

void ObstacleManager::predict(Entry& e, int64_t to_ns) const {
  const double dt = seconds(to_ns - e.filter_ns);
  if (dt <= 0) return;
  Eigen::Map<Vec4> x(e.x.data());
  Eigen::Map<Mat4> P(e.P.data());
  Mat4 F = Mat4::Identity();
  F(0, 2) = dt;
  F(1, 3) = dt;
  // Discrete white-acceleration noise, same form as the tracker's NCV model (paper eq. 1).
  const double q = cfg_.accel_sigma_mps2 * cfg_.accel_sigma_mps2;
  const double a = q * dt * dt * dt * dt / 4, b = q * dt * dt * dt / 2, c = q * dt * dt;
  Mat4 Q = Mat4::Zero();
  Q(0, 0) = Q(1, 1) = a;
  Q(0, 2) = Q(2, 0) = Q(1, 3) = Q(3, 1) = b;
  Q(2, 2) = Q(3, 3) = c;
  x = F * x;
  P = F * P * F.transpose() + Q;
  e.filter_ns = to_ns;
}

void ObstacleManager::start(Entry& e, const Measurement& m) const {
  e.x = {m.north_m, m.east_m, m.v_north_mps, m.v_east_mps};
  e.P.fill(0);
  const double sp = cfg_.init_sigma_pos_m * cfg_.init_sigma_pos_m;
  const double sv = cfg_.init_sigma_vel_mps * cfg_.init_sigma_vel_mps;
  e.P[0] = e.P[5] = sp;
  e.P[10] = e.P[15] = sv;
  e.filter_ns = m.stamp_ns;
  e.first_ns =
      (m.source == Source::kTrack && m.first_stamp_ns > 0 && m.first_stamp_ns <= m.stamp_ns)
          ? m.first_stamp_ns
          : m.stamp_ns;
  e.lost = false;
  e.lost_since_ns = 0;
}

void ObstacleManager::correct(Entry& e, const Measurement& m) const {
  Eigen::Map<Vec4> x(e.x.data());
  Eigen::Map<Mat4> P(e.P.data());
  const Vec4 z(m.north_m, m.east_m, m.v_north_mps, m.v_east_mps);
  Mat4 R = Mat4::Zero();
  R(0, 0) = R(1, 1) = cfg_.meas_sigma_pos_m * cfg_.meas_sigma_pos_m;
  R(2, 2) = R(3, 3) = cfg_.meas_sigma_vel_mps * cfg_.meas_sigma_vel_mps;
  const Mat4 S = P + R;  // H = I
  const Mat4 K = P * S.inverse();
  x += K * (z - x);
  // Joseph form keeps P symmetric positive definite over long runs.
  const Mat4 IK = Mat4::Identity() - K;
  P = IK * P * IK.transpose() + K * R * K.transpose();
}

void ObstacleManager::terminate(Entry& e, int64_t at_ns, const char* why) {
  e.lost = true;
  e.lost_since_ns = at_ns;
  info(label(e.source, e.id) + " lost (" + why + "), predicting open loop");
}

bool ObstacleManager::update(Source source, int64_t stamp_ns, const std::vector<Measurement>& scan,
                             bool complete) {
  const uint32_t src = static_cast<uint32_t>(source);
  auto last = last_scan_ns_.find(src);
  if (last != last_scan_ns_.end() && stamp_ns < last->second) {
    std::ostringstream o;
    o << source_name(source) << " scan rejected: time went backwards (" << stamp_ns << " ns < "
      << last->second << " ns)";
    warn(o.str());
    return false;
  }
  last_scan_ns_[src] = stamp_ns;

  std::vector<uint64_t> seen;
  seen.reserve(scan.size());
  for (Measurement m : scan) {
    m.source = source;
    if (m.stamp_ns == 0) m.stamp_ns = stamp_ns;
    const Key key{src, m.id};
    std::string why;
    if (!sane(m, &why)) {
      warn(label(source, m.id) + " measurement rejected: " + why);
      // A corrupt datum says nothing about whether the vessel is still there; keep
      // the obstacle as it was rather than declaring it lost.
      seen.push_back(m.id);
      continue;
    }
    if (have_own_ && cfg_.max_range_m > 0 &&
        std::hypot(m.north_m - own_n_, m.east_m - own_e_) > cfg_.max_range_m) {
      continue;  // out of range: treated as not seen (fades out like a lost track)
    }
    seen.push_back(m.id);
    double len = m.length_m;
    if (!std::isfinite(len) || len < 0) {
      warn(label(source, m.id) + " length " + std::to_string(len) +
           " m invalid, using default_length_m");
      len = 0;
    }
    double wid = m.width_m;
    if (!std::isfinite(wid) || wid < 0) wid = 0;

    auto it = entries_.find(key);
    if (it == entries_.end()) {
      if (m.terminated) continue;  // never seen alive: nothing to keep
      Entry e{};
      e.source = source;
      e.id = m.id;
      start(e, m);
      it = entries_.emplace(key, e).first;
      info(label(source, m.id) + " new obstacle");
    } else {
      Entry& e = it->second;
      if (m.stamp_ns < e.filter_ns) {
        warn(label(source, m.id) + " measurement rejected: time went backwards");
        continue;
      }
      predict(e, m.stamp_ns);
      const double dn = m.north_m - e.x[0], de = m.east_m - e.x[1];
      const double s =
          std::sqrt(e.P[0] + e.P[5] + 2 * cfg_.meas_sigma_pos_m * cfg_.meas_sigma_pos_m);
      const double gate = std::max(cfg_.jump_gate_m, cfg_.jump_gate_sigmas * s);
      if (std::hypot(dn, de) > gate) {
        std::ostringstream o;
        o << label(source, m.id) << " jumped " << std::hypot(dn, de) << " m (gate " << gate
          << " m): id reused for another vessel? restarting the obstacle";
        warn(o.str());
        start(e, m);
        e.first_ns = m.stamp_ns;  // a new vessel: its age starts now
      } else {
        if (e.lost) info(label(source, m.id) + " regained");
        e.lost = false;
        correct(e, m);
      }
    }
    Entry& e = it->second;
    e.length_m = (cfg_.use_source_length && len > 0) ? len : cfg_.default_length_m;
    e.width_m = (cfg_.use_source_length && wid > 0) ? wid : cfg_.default_width_m;
    if (m.terminated && !e.lost) {
      const double alive = seconds(m.stamp_ns - e.first_ns);
      if (alive < cfg_.t_min_track_s) {
        info(label(source, m.id) + " terminated after " + std::to_string(alive) +
             " s < t_min_track_s: dropped at once");
        entries_.erase(it);
      } else {
        terminate(e, m.stamp_ns, "terminated by source");
      }
    }
  }

  if (complete) {
    std::sort(seen.begin(), seen.end());
    for (auto it = entries_.begin(); it != entries_.end();) {
      Entry& e = it->second;
      if (e.source != source || e.lost || std::binary_search(seen.begin(), seen.end(), e.id)) {
        ++it;
        continue;
      }
      const double alive = seconds(stamp_ns - e.first_ns);
      if (alive < cfg_.t_min_track_s) {
        info(label(source, e.id) + " disappeared after " + std::to_string(alive) +
             " s < t_min_track_s: dropped at once");
        it = entries_.erase(it);
      } else {
        terminate(e, stamp_ns, "missing from scan");
        ++it;
      }
    }
  }
  return true;
}

std::vector<Obstacle> ObstacleManager::obstacles(int64_t now_ns) {
  std::vector<Obstacle> out;
  out.reserve(entries_.size());
  for (auto it = entries_.begin(); it != entries_.end();) {
    Entry e = it->second;  // predict a copy: the output never changes the filter
    predict(e, now_ns);
    const double t_lost = e.lost ? std::max(0.0, seconds(now_ns - e.lost_since_ns)) : 0.0;
    const double sig_pos = std::sqrt(std::max(e.P[0], e.P[5]));
    if (e.lost && (t_lost > cfg_.t_lost_max_s || sig_pos > cfg_.max_position_sigma_m)) {
      std::ostringstream o;
      o << label(e.source, e.id) << " dropped: lost " << t_lost << " s, position sigma " << sig_pos
        << " m";
      info(o.str());
      it = entries_.erase(it);
      continue;
    }
    Obstacle o;
    o.source = e.source;
    o.id = e.id;
    o.lost = e.lost;
    o.north_m = e.x[0];
    o.east_m = e.x[1];
    o.v_north_mps = e.x[2];
    o.v_east_mps = e.x[3];
    speed_course(e.x[2], e.x[3], e.P[10], e.P[11], e.P[15], &o.speed_mps, &o.course_rad,
                 &o.sigma_speed_mps, &o.sigma_course_rad);
    o.cov = e.P;
    o.length_m = e.length_m;
    o.width_m = e.width_m;
    o.age_s = std::max(0.0, seconds(now_ns - e.first_ns));
    o.time_lost_s = t_lost;
    o.loss_factor = e.lost ? loss_factor(t_lost, cfg_.sample_time_s, cfg_.q_l) : 1.0;
    out.push_back(o);
    ++it;
  }
  return out;
}

}  // namespace pelorus::obstacle_manager
