// Obstacle manager core -> SB-MPC core in closed loop (libs/marine own ship), with
// tracks produced by a scripted "tracker": the paper's robustness situations.
// Own ship heads north (NED) at 5 m/s; positive offset = starboard.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "pelorus/marine/autopilot.hpp"
#include "pelorus/marine/vessel_model.hpp"
#include "pelorus/marine/vessel_params.hpp"
#include "pelorus/obstacle_manager/obstacle_manager.hpp"
#include "pelorus/sbmpc/sbmpc.hpp"

namespace pelorus::sbmpc {
namespace {

namespace om = pelorus::obstacle_manager;
constexpr int64_t kS = 1000000000LL;

struct Track {
  uint64_t id;
  double first_s;     // track start
  double end_s;       // terminated at (inf = never)
  double dn, de;      // position bias
  double course_deg;  // reported course
};

// Runs `duration` s; the true vessel starts at (n0, e0) with course/speed; every track
// reports it (with its bias and course) once a second while alive. Returns the offsets.
std::vector<double> run_chain(const std::vector<Track>& tracks, double n0, double e0,
                              double course_deg, double speed, double duration) {
  const auto vp = marine::telemetron_params();
  marine::VesselModel model(vp);
  marine::Autopilot ap(vp);
  marine::VesselState s;
  s.u = 5;
  om::ObstacleManager mgr({});
  Sbmpc mpc(Params{}, vp);
  double vn = n0, ve = e0;
  const double c = course_deg * kDeg;
  double chi = 0, u = 1;
  std::vector<double> offsets;
  for (int i = 0; i * 0.1 <= duration; ++i) {
    const double t = i * 0.1;
    const double T = t + 1000;  // host time: keeps track starts before t = 0 positive
    if (i % 10 == 0) {
      std::vector<om::Measurement> scan;
      for (const Track& tr : tracks) {
        if (T < tr.first_s || T > tr.end_s + 0.5) continue;
        om::Measurement m;
        m.id = tr.id;
        m.north_m = vn + tr.dn;
        m.east_m = ve + tr.de;
        m.v_north_mps = speed * std::cos(tr.course_deg * kDeg);
        m.v_east_mps = speed * std::sin(tr.course_deg * kDeg);
        m.first_stamp_ns = int64_t(tr.first_s * kS);
        m.stamp_ns = int64_t(T * kS);
        m.terminated = T >= tr.end_s;
        scan.push_back(m);
      }
      mgr.update(om::Source::kTrack, int64_t(T * kS), scan, true);
    }
    if (i % 50 == 0) {
      DecisionInput in;
      in.own = s;
      in.hold = {0, 5};
      for (const om::Obstacle& o : mgr.obstacles(int64_t(T * kS))) {
        ObstacleInput x;
        x.id = o.id;
        x.north_m = o.north_m;
        x.east_m = o.east_m;
        x.speed_mps = o.speed_mps;
        x.course_rad = o.course_rad;
        x.sigma_speed_mps = o.sigma_speed_mps;
        x.sigma_course_rad = o.sigma_course_rad;
        x.length_m = o.length_m;
        x.loss_factor = o.loss_factor;
        x.age_s = o.age_s;
        in.obstacles.push_back(x);
      }
      const Decision& d = mpc.decide(in);
      chi = d.course_offset_rad;
      u = d.speed_factor;
      offsets.push_back(chi);
    }
    model.step(s, ap.compute(s, chi, 5 * u, 0.1), 0.1);
    vn += speed * std::cos(c) * 0.1;
    ve += speed * std::sin(c) * 0.1;
  }
  return offsets;
}

// Track times are given relative to the run start and shifted like T above.
Track track(uint64_t id, double first, double end, double dn, double de, double crs) {
  return Track{id, first + 1000, end + 1000, dn, de, crs};
}

TEST(sbmpc_chain, Fig3ShortTrackTerminatedLongTrackSurvivesSlightReactionNED) {
  // Fig. 3: the same crossing-from-starboard vessel is seen as a short track on a
  // collision course (alive 80 s > t_min) and a long track with a deviating estimate.
  // When the short track is terminated at t = 60 s the hazard picture changes abruptly;
  // the reaction must stay slight: no turn to port, at most 15 deg per decision.
  const std::vector<Track> tr = {track(1, -300, 1e9, 150, 0, 255),  // long, biased
                                 track(2, -20, 60, 0, 0, 270)};     // short, on collision
  const auto off = run_chain(tr, 1500, 1500, 270, 5, 140);
  for (size_t k = 0; k < off.size(); ++k) std::printf("%.0f ", off[k] / kDeg);
  std::printf("\n");
  ASSERT_GT(off.size(), 20u);
  for (size_t k = 1; k < off.size(); ++k) EXPECT_GE(off[k], 0.0) << "decision " << k;
  for (size_t k = 12; k <= 16; ++k)  // t = 60..80 s: termination and fade-out
    EXPECT_LE(std::abs(off[k] - off[k - 1]), 15 * kDeg + 1e-9) << "decision " << k;
}

TEST(sbmpc_chain, FalseTrackShorterThanTminNoManoeuvreThroughManager) {
  // A 10 s false track 800 m ahead on a head-on course: the manager drops it at
  // termination (alive < t_min) and SB-MPC ignores it while young.
  const auto off = run_chain({track(5, 30, 40, 0, 0, 180)}, 950, 0, 180, 5, 80);
  for (double o : off) EXPECT_EQ(o, 0.0);
  // The same report from a track with a long history does cause a manoeuvre.
  const auto real = run_chain({track(5, -100, 40, 0, 0, 180)}, 950, 0, 180, 5, 80);
  double max_off = 0;
  for (double o : real) max_off = std::max(max_off, std::abs(o));
  EXPECT_GT(max_off, 0.0);
}

}  // namespace
}  // namespace pelorus::sbmpc
