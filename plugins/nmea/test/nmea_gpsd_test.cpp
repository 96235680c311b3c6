// Debian's gpsd tools as the other end: gpsfake replays an NMEA log into a
// private gpsd, and our input node reads gpsd's NMEA stream over TCP (the
// `tcp_init` WATCH command), as it would on a vessel where gpsd owns the GNSS.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <thread>

#include "fake_host.hpp"
#include "pelorus/nmea/geo.hpp"
#include "pelorus/nmea/sentence.hpp"

extern char** environ;
namespace fs = std::filesystem;
using namespace pelorus::nmea;

TEST(NmeaGpsd, GpsfakeReplayIsParsedByTheInputNode) {
  if (!fs::exists("/usr/bin/gpsfake") || !fs::exists("/usr/sbin/gpsd")) {
    GTEST_SKIP() << "gpsfake/gpsd not installed (Debian packages gpsd, gpsd-clients)";
  }
  fs::path dir = fs::path(PELORUS_BINARY_DIR) / "nmea_test_tmp" / "gpsd";
  fs::create_directories(dir);
  fs::path log = dir / "track.nmea";
  {
    std::ofstream o(log, std::ios::binary);
    for (int i = 0; i < 80; ++i) {
      char t[16], lat[16];
      std::snprintf(t, sizeof t, "1200%02d.00", i % 60 + 0);
      if (i >= 60) std::snprintf(t, sizeof t, "1201%02d.00", i - 60);
      std::snprintf(lat, sizeof lat, "6325.%04d", 8300 + 10 * i);  // 18.5 m north per fix
      o << finish_sentence(std::string("$GPRMC,") + t + ",A," + lat +
                           ",N,01023.7060,E,5.0,0.0,141226,,,A");
      o << finish_sentence(std::string("$GPGGA,") + t + "," + lat +
                           ",N,01023.7060,E,1,09,0.9,10.0,M,40.0,M,,");
    }
  }
  const int port = 20000 + static_cast<int>(getpid() % 20000);
  std::string port_s = std::to_string(port);
  std::vector<std::string> args = {"/usr/bin/gpsfake", "-1", "-q", "-P", port_s, "-c", "0.05",
                                   log.string()};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);  // own group: we end gpsd with it
  posix_spawnattr_setpgroup(&attr, 0);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, argv[0], nullptr, &attr, argv.data(), environ), 0);
  posix_spawnattr_destroy(&attr);

  nmea_test::Library lib(std::string(PELORUS_PLUGIN_DIR) + "/pelorus_nmea.so");
  nmea_test::Node n(lib, "org.pelorus.nmea.input",
                    {{"source", "tcp"},
                     {"host", "127.0.0.1"},
                     {"port", port_s},
                     {"tcp_init", "?WATCH={\"enable\":true,\"nmea\":true}"},
                     {"reconnect_s", "0.2"},
                     {"log_rejections", "5"},
                     {"origin_lat_deg", "63.43"},
                     {"origin_lon_deg", "10.395"}});
  ASSERT_EQ(n.configure(), PEL_OK) << n.error();
  ASSERT_EQ(n.activate(), PEL_OK) << n.error();
  // Wall-clock loop with a generous deadline; the assertions are on content only.
  auto start = std::chrono::steady_clock::now();
  std::set<long> norths;
  while (std::chrono::steady_clock::now() - start < std::chrono::seconds(40) &&
         norths.size() < 10) {
    int64_t now = std::chrono::duration_cast<std::chrono::nanoseconds>(
                      std::chrono::steady_clock::now() - start)
                      .count();
    ASSERT_EQ(n.step(now), PEL_OK) << n.error();
    for (const auto& m : n.out.nav)
      if (m.valid & PEL_NAV_VALID_POSITION) norths.insert(std::lround(m.north_m * 10));
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  n.deactivate();
  kill(-pid, SIGTERM);
  int st = 0;
  waitpid(pid, &st, 0);

  ASSERT_GE(norths.size(), 10u) << "no NMEA from gpsd on port " << port;
  // Every published position is one of the log's fixes, converted to NED.
  LocalFrame f(63.43, 10.395);
  std::set<long> expected;
  for (int i = 0; i < 80; ++i) {
    double north = 0, east = 0;
    f.to_ned(63 + (25.83 + 0.001 * i) / 60.0, 10 + 23.706 / 60.0, north, east);
    expected.insert(std::lround(north * 10));
  }
  for (long v : norths) EXPECT_TRUE(expected.count(v)) << v / 10.0;
  const auto& last = n.out.nav.back();
  EXPECT_TRUE(last.valid & PEL_NAV_VALID_VELOCITY);
  EXPECT_NEAR(last.speed_mps, 5.0 * 1852.0 / 3600.0, 1e-9);
}
