// Own-ship prediction for SB-MPC (see predictor.hpp).
#include "pelorus/marine/predictor.hpp"

#include <algorithm>
#include <cmath>

namespace pelorus::marine {
namespace {

struct Steps {
  long total = 0;    // integration steps over the horizon
  long per_out = 1;  // integration steps between output samples
};

Steps steps_for(const PredictionConfig& cfg) {
  Steps s;
  if (!(cfg.dt > 0.0) || !(cfg.horizon >= 0.0)) return s;
  s.total = std::lround(std::floor(cfg.horizon / cfg.dt + 1e-9));
  s.per_out = std::max(1L, std::lround(cfg.output_interval / cfg.dt));
  return s;
}

inline void write(PredictionSample& o, double t, const VesselState& s) {
  const GroundVelocity g = ground_velocity(s);
  o.t = t;
  o.north = s.north;
  o.east = s.east;
  o.heading = s.heading;
  o.course = g.course;
  o.speed = g.speed;
  o.v_north = g.v_north;
  o.v_east = g.v_east;
}

// One loop for both modes; `Ref` returns (chi_d, u_d) for the current state.
template <class Ref>
std::size_t run(const VesselModel& model, Autopilot ap, const VesselState& initial, double chi_m,
                double u_m, const PredictionConfig& cfg, std::span<PredictionSample> out,
                Ref&& ref) {
  const Steps st = steps_for(cfg);
  const std::size_t want = prediction_sample_count(cfg);
  const std::size_t cap = std::min(want, out.size());
  if (cap == 0) return 0;
  VesselState s = initial;
  std::size_t k = 0;
  write(out[k++], 0.0, s);
  for (long i = 1; i <= st.total && k < cap; ++i) {
    double chi_d = 0.0, u_d = 0.0;
    ref(s, chi_d, u_d);
    const Tau tau = ap.compute(s, chi_d + chi_m, u_d * u_m, cfg.dt);
    model.step(s, tau, cfg.dt, cfg.current);
    if (i % st.per_out == 0) write(out[k++], static_cast<double>(i) * cfg.dt, s);
  }
  return k;
}

}  // namespace

std::size_t prediction_sample_count(const PredictionConfig& cfg) {
  const Steps st = steps_for(cfg);
  if (st.total == 0 && !(cfg.dt > 0.0)) return 0;
  return static_cast<std::size_t>(st.total / st.per_out) + 1;
}

std::size_t predict_own_ship(const VesselModel& model, const Autopilot& autopilot,
                             const VesselState& initial, const LosGuidance& guidance,
                             double course_offset_rad, double speed_factor,
                             const PredictionConfig& cfg, std::span<PredictionSample> out) {
  LosState ls = guidance.state();
  return run(model, autopilot, initial, course_offset_rad, speed_factor, cfg, out,
             [&](const VesselState& s, double& chi, double& u) {
               const Reference r = guidance.evaluate(ls, s.north, s.east);
               chi = r.course;
               u = r.speed;
             });
}

std::size_t predict_own_ship_course_hold(const VesselModel& model, const Autopilot& autopilot,
                                         const VesselState& initial, double course_d,
                                         double speed_d, double course_offset_rad,
                                         double speed_factor, const PredictionConfig& cfg,
                                         std::span<PredictionSample> out) {
  return run(model, autopilot, initial, course_offset_rad, speed_factor, cfg, out,
             [&](const VesselState&, double& chi, double& u) {
               chi = course_d;
               u = speed_d;
             });
}

}  // namespace pelorus::marine
