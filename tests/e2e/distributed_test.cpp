// The default graph split over two `pelorus` processes connected by DDS
// (configs/split.yaml): the same decisions as the single-process run, and a
// network cut between two hosts (network namespaces joined by a veth pair)
// that is reported, survived and recovered from.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "process.hpp"

namespace fs = std::filesystem;
using pelorus_test::bin;
using pelorus_test::sh;
using pelorus_test::slurp;
using pelorus_test::spawn;
using pelorus_test::wait_exit;

namespace {

constexpr double kDsafe = 185.2;
const double kPi = std::acos(-1.0);
const std::string kSrc = PELORUS_SOURCE_DIR;

bool have_dds() {
  return fs::exists(std::string(PELORUS_PLUGIN_DIR) + "/pelorus_dds.so");
}

fs::path tmp(const std::string& name) {
  auto d = fs::temp_directory_path() / ("pelorus_dist_" + std::to_string(getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A DDS domain per test process so that concurrent runs never talk to each other.
int domain() {
  return 10 + int(getpid() % 200);
}

struct Command {
  double t_s, chi_rad, u_m;
};

std::vector<Command> commands(const fs::path& mcap) {
  std::vector<Command> out;
  std::istringstream csv(
      sh(bin() + " export " + mcap.string() + " --topic /colav/colav --format csv"));
  std::string line;
  std::getline(csv, line);
  while (std::getline(csv, line)) {
    std::vector<std::string> c;
    std::stringstream ls(line);
    std::string x;
    while (std::getline(ls, x, ',')) c.push_back(x);
    if (c.size() >= 6) out.push_back({std::stod(c[0]) * 1e-9, std::stod(c[4]), std::stod(c[5])});
  }
  return out;
}

// First command with |chi_m| >= 15 deg or u_m < 1 (the eval definition).
std::pair<double, std::string> first_manoeuvre(const std::vector<Command>& cs) {
  for (const auto& c : cs)
    if (std::abs(c.chi_rad) >= 15 * kPi / 180 - 1e-9 || c.u_m < 1)
      return {c.t_s, std::abs(c.chi_rad) >= 15 * kPi / 180 - 1e-9
                         ? (c.chi_rad > 0 ? "starboard" : "port")
                         : "speed"};
  return {-1, "none"};
}

double closest(const fs::path& summary) {
  std::string js = slurp(summary);
  std::regex ca("\"closest_approach_m\": ([0-9.eE+-]+)");
  double m = 1e18;
  for (std::sregex_iterator it(js.begin(), js.end(), ca), end; it != end; ++it)
    m = std::min(m, std::stod((*it)[1]));
  return m;
}

std::string run_args(const fs::path& dir, const std::string& extra) {
  return "run " + kSrc +
         "/configs/split.yaml --set transport.domain_id=" + std::to_string(domain()) +
         " --set sim.summary_out=" + (dir / "summary.json").string() + " --log-level info " + extra;
}

}  // namespace

// Acceptance (issue 9): the default graph in two processes decides like the
// single-process run. Tolerance: a cross-process connection is delivered one
// tick later (as with `delay: true`), so tracks reach the obstacle manager
// up to 50 ms later; the decisions must agree on the side of the first
// manoeuvre, its time within 10 s (two SB-MPC periods), the closest approach
// within 10 m, and at least 90 % of all commands must be identical.
TEST(E2eDistributed, DefaultGraphInTwoProcessesDecidesLikeOne_NED) {
  if (!have_dds()) GTEST_SKIP() << "plugins/dds not built (Fast DDS missing at configure time)";
  const std::string dur = " --duration 700";
  auto one = tmp("one");
  int c1 = -1;
  std::string log1 =
      sh(bin() + " " + run_args(one, "--record " + (one / "run.mcap").string() + dur), &c1);
  ASSERT_EQ(c1, 0) << log1;

  auto two = tmp("two");
  pid_t radar =
      spawn(bin() + " " +
            run_args(two, "--process radar --record " + (two / "radar.mcap").string() + dur) +
            " > " + (two / "radar.log").string() + " 2>&1");
  int c2 = -1;
  std::string log2 =
      sh(bin() + " " +
             run_args(two, "--process control --record " + (two / "control.mcap").string() + dur),
         &c2);
  int cr = wait_exit(radar);
  ASSERT_EQ(c2, 0) << log2;
  ASSERT_EQ(cr, 0) << slurp(two / "radar.log");

  auto a = commands(one / "run.mcap"), b = commands(two / "control.mcap");
  ASSERT_GT(a.size(), 100u);
  ASSERT_EQ(a.size(), b.size());
  size_t same = 0;
  for (size_t i = 0; i < a.size(); ++i)
    same += a[i].t_s == b[i].t_s && std::abs(a[i].chi_rad - b[i].chi_rad) < 1e-9 &&
            std::abs(a[i].u_m - b[i].u_m) < 1e-9;
  std::printf("identical commands: %zu of %zu; closest approach and first manoeuvre below\n", same,
              a.size());
  EXPECT_GE(double(same) / double(a.size()), 0.9) << same << " of " << a.size();
  auto fa = first_manoeuvre(a), fb = first_manoeuvre(b);
  EXPECT_EQ(fa.second, "starboard");
  EXPECT_EQ(fb.second, fa.second);
  EXPECT_NEAR(fb.first, fa.first, 10.0);
  double da = closest(one / "summary.json"), db = closest(two / "summary.json");
  EXPECT_GE(da, kDsafe);
  EXPECT_GE(db, kDsafe);
  std::printf("single: %.1f m, first %s at %.0f s; two processes: %.1f m, first %s at %.0f s\n", da,
              fa.second.c_str(), fa.first, db, fb.second.c_str(), fb.first);
  EXPECT_NEAR(db, da, 10.0);
}

namespace {

// Two network namespaces joined by a veth pair: two test hosts on one machine.
struct TwoHosts {
  std::string a, b, va, vb;
  bool ok = false;
  std::string why;
  TwoHosts() {
    std::string id = std::to_string(getpid() % 100000);
    a = "pela" + id;
    b = "pelb" + id;
    va = "pva" + id;
    vb = "pvb" + id;
    if (geteuid() != 0) {
      why = "needs root for network namespaces";
      return;
    }
    int code = 0;
    std::string cmds = "ip netns add " + a + " && ip netns add " + b + " && ip link add " + va +
                       " type veth peer name " + vb + " && ip link set " + va + " netns " + a +
                       " && ip link set " + vb + " netns " + b + " && ip -n " + a +
                       " addr add 10.77.0.1/24 dev " + va + " && ip -n " + b +
                       " addr add 10.77.0.2/24 dev " + vb + " && ip -n " + a + " link set " + va +
                       " up && ip -n " + b + " link set " + vb + " up && ip -n " + a +
                       " link set lo up && ip -n " + b + " link set lo up";
    why = sh(cmds, &code);
    ok = code == 0;
    if (!ok) why = "cannot create network namespaces here: " + why;
  }
  ~TwoHosts() { sh("ip netns del " + a + "; ip netns del " + b); }
  void link(bool up) { sh("ip -n " + a + " link set " + va + (up ? " up" : " down")); }
};

// Recorded messages of one topic: their log times, s.
std::vector<double> times(const fs::path& mcap, const std::string& topic) {
  std::vector<double> t;
  std::istringstream csv(
      sh(bin() + " export " + mcap.string() + " --topic " + topic + " --format csv"));
  std::string line;
  std::getline(csv, line);
  while (std::getline(csv, line)) t.push_back(std::stod(line.substr(0, line.find(','))) * 1e-9);
  return t;
}

double max_gap(const std::vector<double>& t) {
  double g = 0;
  for (size_t i = 1; i < t.size(); ++i) g = std::max(g, t[i] - t[i - 1]);
  return g;
}

}  // namespace

// Acceptance (issue 9): radar host and control host; the link is cut for 20 s
// and restored. No crash, the fault is reported (log + /_pelorus/links), the
// obstacle manager treats the tracks as lost, SB-MPC keeps commanding, and the
// control side records without a gap.
TEST(E2eDistributed, NetworkCutBetweenTwoHostsIsReportedAndSurvived_NED) {
  if (!have_dds()) GTEST_SKIP() << "plugins/dds not built (Fast DDS missing at configure time)";
  TwoHosts hosts;
  if (!hosts.ok) GTEST_SKIP() << hosts.why;
  auto dir = tmp("netns");
  // Wall clock: each host runs on its own clock, as on a vessel.
  // The ideal world: the check below needs confirmed tracks within this 60 s run, and the
  // realistic world's tracker (clutter density 4.5e-6 /m^2, initial existence 1.8e-3) first
  // confirms the Fig. 4 targets at ~2.5 km, after ~145 s.
  std::string common =
      " --clock wall --duration 60 --set transport.transport=udp --set vars.world=ideal";
  pid_t control =
      spawn("ip netns exec " + hosts.a + " " + bin() + " " +
            run_args(dir, "--process control --record " + (dir / "control.mcap").string() + common +
                              " --set transport.peers=10.77.0.2") +
            " > " + (dir / "control.log").string() + " 2>&1");
  pid_t radar = spawn("ip netns exec " + hosts.b + " " + bin() + " " +
                      run_args(dir, "--process radar --record " + (dir / "radar.mcap").string() +
                                        common + " --set transport.peers=10.77.0.1") +
                      " > " + (dir / "radar.log").string() + " 2>&1");
  std::this_thread::sleep_for(std::chrono::seconds(15));
  hosts.link(false);
  std::this_thread::sleep_for(std::chrono::seconds(20));
  hosts.link(true);
  int cc = wait_exit(control), cr = wait_exit(radar);
  std::string clog = slurp(dir / "control.log"), rlog = slurp(dir / "radar.log");
  ASSERT_EQ(cc, 0) << clog;
  ASSERT_EQ(cr, 0) << rlog;
  // Reported, and recovered after the cut.
  EXPECT_NE(clog.find("link tracker.tracks -> obstacles.tracks lost"), std::string::npos) << clog;
  EXPECT_NE(clog.find("tracker link lost: treating its tracks as lost"), std::string::npos) << clog;
  EXPECT_NE(clog.find("link tracker.tracks -> obstacles.tracks is back"), std::string::npos)
      << clog;
  auto links = sh(bin() + " export " + (dir / "control.mcap").string() +
                  " --topic /_pelorus/links --format jsonl");
  EXPECT_NE(links.find("\"connection\": \"tracker.tracks -> obstacles.tracks\", \"topic\": "
                       "\"pelorus/default_split/tracker/tracks/obstacles/tracks\", \"status\": "
                       "\"lost\""),
            std::string::npos)
      << links;
  EXPECT_NE(links.find("\"status\": \"alive\""), std::string::npos) << links;
  // Decisions continue through the cut: one command every 5 s, no gap.
  auto colav = times(dir / "control.mcap", "/colav/colav");
  EXPECT_GE(colav.size(), 11u);
  EXPECT_LT(max_gap(colav), 5.5);
  // Nothing lost on the side that stayed up: the simulator's 10 Hz navigation is complete.
  auto nav = times(dir / "control.mcap", "/sim/nav");
  EXPECT_GE(nav.size(), 590u);
  EXPECT_LT(max_gap(nav), 0.5);
  // The radar side kept tracking through the cut (one scan per 2.8 s revolution).
  auto tracks = times(dir / "radar.mcap", "/tracker/tracks");
  EXPECT_GE(tracks.size(), 15u);
  EXPECT_LT(max_gap(tracks), 6.0);
}
