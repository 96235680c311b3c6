// Tests of the DDS transport plugin through the built module and its
// pel_transport_t table, the way the host uses it: two (or three) plugin
// instances in this process, each with its own DomainParticipant, talking
// over UDP on loopback (Fast DDS' in-process shortcut is off, see the README).
// A killed writer is simulated with a child process (this executable,
// re-executed in "writer" mode before main), because only a process that
// dies without saying goodbye exercises the liveliness lease.
#include <gtest/gtest.h>
#include <pelorus/abi/transport.h>
#include <signal.h>
#include <spawn.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <memory>
#include <pelorus/sdk/testing.hpp>
#include <string>
#include <thread>
#include <vector>

#include "names.hpp"

extern char** environ;

#if defined(__SANITIZE_ADDRESS__)
// Fast DDS 2.9 itself deletes an object through a pointer of the wrong
// (smaller) type in RTPSReader::~RTPSReader (inside libfastrtps.so, reached
// from DataReader deletion). ASan's suppression files cannot silence this
// class of report, so only this one check is turned off, for this binary;
// every other ASan/UBSan check stays on. See README "Sanitizers".
extern "C" const char* __asan_default_options() {
  return "new_delete_type_mismatch=0";
}
#endif

namespace {

using pelorus::testing::FakeHost;
using Clock = std::chrono::steady_clock;

// One domain per test process so that concurrent test runs (ctest -j, other
// checkouts) never see each other's participants.
int test_domain() {
  return 1 + int(getpid() % 200);
}
// Topics carry the pid as well, in case two runs still share a domain.
std::string tp(const std::string& base) {
  return base + "/p" + std::to_string(getpid());
}

struct Peer {
  std::unique_ptr<FakeHost> host;
  const pel_transport_t* t = nullptr;
};

Peer make_peer(const std::string& name, const std::string& transport = "udp",
               int domain = test_domain()) {
  Peer p;
  p.host = std::make_unique<FakeHost>(DDS_PLUGIN, "org.pelorus.dds", name);
  p.host->set("domain_id", std::to_string(domain));
  p.host->set("transport", "\"" + transport + "\"");
  // Unicast discovery on loopback works even where multicast does not.
  if (transport != "shm") p.host->set("peers", "\"127.0.0.1\"");
  if (p.host->create_and_configure() != PEL_OK)
    throw std::runtime_error("configure: " + p.host->last_error());
  if (p.host->activate() != PEL_OK) throw std::runtime_error("activate: " + p.host->last_error());
  p.t = static_cast<const pel_transport_t*>(p.host->extension(PEL_EXT_TRANSPORT));
  if (!p.t) throw std::runtime_error("no transport extension");
  return p;
}

pel_qos_t qos(bool reliable, uint32_t depth, int64_t lease_ns = 0, int64_t deadline_ns = 0) {
  pel_qos_t q{};
  q.struct_size = sizeof q;
  q.reliability = reliable ? PEL_QOS_RELIABLE : PEL_QOS_BEST_EFFORT;
  q.history_depth = depth;
  q.deadline_ns = deadline_ns;
  q.liveliness_lease_ns = lease_ns;
  return q;
}

pel_endpoint_status_t reader_status(const pel_transport_t* t, uint32_t id) {
  pel_endpoint_status_t s{};
  s.struct_size = sizeof s;
  EXPECT_EQ(t->reader_status(t, id, &s), PEL_OK) << t->last_error(t);
  return s;
}
pel_endpoint_status_t writer_status(const pel_transport_t* t, uint32_t id) {
  pel_endpoint_status_t s{};
  s.struct_size = sizeof s;
  EXPECT_EQ(t->writer_status(t, id, &s), PEL_OK) << t->last_error(t);
  return s;
}

// Polls `pred` until it holds or `timeout_s` passed. The timeouts are far
// above the expected times: they only keep a broken build from hanging.
bool eventually(const std::function<bool()>& pred, double timeout_s = 20.0) {
  auto end = Clock::now() + std::chrono::duration<double>(timeout_s);
  while (Clock::now() < end) {
    if (pred()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return pred();
}

struct Collected {
  std::vector<std::vector<uint8_t>> samples;
};
void collect(void* user, const void* data, size_t size) {
  auto* c = static_cast<Collected*>(user);
  auto* b = static_cast<const uint8_t*>(data);
  c->samples.emplace_back(b, b + size);
}

uint32_t take_into(const pel_transport_t* t, uint32_t reader, Collected& c) {
  uint32_t n = 0;
  EXPECT_EQ(t->take(t, reader, collect, &c, &n), PEL_OK) << t->last_error(t);
  return n;
}

// Sample i: its index, then bytes derived from it, so corruption, loss and
// reordering are all visible.
std::vector<uint8_t> make_sample(uint32_t i, size_t size) {
  std::vector<uint8_t> v(std::max<size_t>(size, 4));
  std::memcpy(v.data(), &i, 4);
  uint32_t x = i * 2654435761u + 1;
  for (size_t k = 4; k < v.size(); ++k) {
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    v[k] = uint8_t(x);
  }
  return v;
}
uint32_t index_of(const std::vector<uint8_t>& v) {
  uint32_t i = ~0u;
  if (v.size() >= 4) std::memcpy(&i, v.data(), 4);
  return i;
}

void wait_matched(const pel_transport_t* wt, uint32_t w, const pel_transport_t* rt, uint32_t r) {
  ASSERT_TRUE(eventually([&] {
    return writer_status(wt, w).matched == 1 && reader_status(rt, r).matched == 1;
  })) << "writer and reader never matched";
}

// ---------------------------------------------------------------------------
// Child mode: a writer that stays up until it is killed.

constexpr const char* kChildEnv = "PELORUS_DDS_TEST_CHILD";

int run_child_if_asked() {
  const char* spec = std::getenv(kChildEnv);
  if (!spec) return 0;
  prctl(PR_SET_PDEATHSIG, SIGKILL);  // never outlive a crashed test
  // "<domain> <topic> <lease_ns>"
  int domain = 0;
  long long lease = 0;
  char topic[256] = {0};
  if (std::sscanf(spec, "%d %255s %lld", &domain, topic, &lease) != 3) _exit(2);
  try {
    Peer p = make_peer("child", "udp", domain);
    uint32_t w = 0;
    pel_qos_t q = qos(true, 0, lease);
    if (p.t->open_writer(p.t, topic, "pelorus.test.Bytes/1", &q, &w) != PEL_OK) _exit(3);
    for (uint32_t i = 0;; ++i) {
      auto s = make_sample(i, 64);
      p.t->write(p.t, w, s.data(), s.size());
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  } catch (...) {
    _exit(4);
  }
}
[[maybe_unused]] const int g_child = run_child_if_asked();

pid_t spawn_child_writer(int domain, const std::string& topic, int64_t lease_ns) {
  std::string env = std::string(kChildEnv) + "=" + std::to_string(domain) + " " + topic + " " +
                    std::to_string(lease_ns);
  std::vector<std::string> envs;
  for (char** e = environ; *e; ++e) envs.emplace_back(*e);
  envs.push_back(env);
  std::vector<char*> envp;
  for (auto& s : envs) envp.push_back(s.data());
  envp.push_back(nullptr);
  std::string exe = "/proc/self/exe";
  char* argv[] = {exe.data(), nullptr};
  pid_t pid = -1;
  if (posix_spawn(&pid, exe.c_str(), nullptr, nullptr, argv, envp.data()) != 0) return -1;
  return pid;
}

// ---------------------------------------------------------------------------

TEST(dds_Names, TopicMapping) {
  std::string err;
  EXPECT_EQ(pelorus::dds::dds_topic_name("pelorus/fig4/tracker/tracks", &err),
            "rt/pelorus/fig4/tracker/tracks");
  EXPECT_EQ(pelorus::dds::dds_topic_name("pelorus/vessel-network/a.b/c", &err),
            "rt/pelorus/vessel-network/a.b/c");
  EXPECT_TRUE(pelorus::dds::is_ros2_compatible("pelorus/fig4/tracker/tracks"));
  EXPECT_TRUE(pelorus::dds::is_ros2_compatible("pelorus/_clock"));
  EXPECT_FALSE(pelorus::dds::is_ros2_compatible("pelorus/vessel-network/x"));
  EXPECT_FALSE(pelorus::dds::is_ros2_compatible("pelorus/4g/x"));
  for (const char* bad : {"", "/a", "a/", "a//b", "a b", "a\tb", "a#b", "ä"}) {
    err.clear();
    EXPECT_EQ(pelorus::dds::dds_topic_name(bad, &err), "") << bad;
    EXPECT_FALSE(err.empty()) << bad;
  }
  pelorus::dds::dds_topic_name("a/b c", &err);
  EXPECT_NE(err.find("' ' at byte 3"), std::string::npos) << err;
  EXPECT_EQ(pelorus::dds::dds_topic_name(std::string(300, 'a'), &err), "");
  EXPECT_NE(err.find("too long"), std::string::npos) << err;
  EXPECT_EQ(pelorus::dds::dds_topic_name(std::string(252, 'a'), &err).size(), 255u);
}

TEST(dds_Names, TypeMapping) {
  std::string err;
  EXPECT_EQ(pelorus::dds::dds_type_name("pelorus.msg.Tracks/1", &err), "pelorus::msg::Tracks_1");
  EXPECT_EQ(pelorus::dds::dds_type_name("pelorus.msg.RadarSpokes/2", &err),
            "pelorus::msg::RadarSpokes_2");
  EXPECT_EQ(pelorus::dds::dds_type_name("Plain", &err), "Plain");
  for (const char* bad : {"", "a..b", ".a", "a.", "a/", "a b/1", "a.b/1.2", "a-b/1"}) {
    err.clear();
    EXPECT_EQ(pelorus::dds::dds_type_name(bad, &err), "") << bad;
    EXPECT_FALSE(err.empty()) << bad;
  }
}

TEST(dds_Params, InvalidValuesGiveClearErrors) {
  struct Case {
    const char* name;
    const char* value;
    const char* expect;  // in last_error
  };
  const Case cases[] = {
      {"domain_id", "233", "domain_id"},
      {"domain_id", "-1", "domain_id"},
      {"transport", "\"tcp\"", "parameter 'transport' = 'tcp' is not one of: udp, shm, default"},
      {"peers", "\"10.0.0.1,,10.0.0.2\"", "entry 1 is empty"},
      {"peers", "\"10.0.0.1, host.example\"", "entry 1 'host.example' is not a dotted-quad"},
      {"peers", "\"239.255.0.1\"", "multicast"},
      {"interface", "\"eth0\"", "parameter 'interface'"},
      {"interface", "\"0.0.0.0\"", "unspecified"},
  };
  for (const auto& c : cases) {
    FakeHost h(DDS_PLUGIN, "org.pelorus.dds", "bad");
    h.set(c.name, c.value);
    EXPECT_EQ(h.create_and_configure(), PEL_ERR_CONFIG) << c.name << "=" << c.value;
    EXPECT_NE(h.last_error().find(c.expect), std::string::npos)
        << c.name << "=" << c.value << ": " << h.last_error();
  }
  FakeHost h(DDS_PLUGIN, "org.pelorus.dds", "bad");
  h.set("transport", "\"shm\"");
  h.set("peers", "\"10.0.0.1\"");
  EXPECT_EQ(h.create_and_configure(), PEL_ERR_CONFIG);
  EXPECT_NE(h.last_error().find("does not use them"), std::string::npos) << h.last_error();
}

TEST(dds_Params, DescriptorAndLifecycleWithoutActivate) {
  FakeHost h(DDS_PLUGIN, "org.pelorus.dds", "idle");
  EXPECT_EQ(h.descriptor()->kind, uint32_t(PEL_KIND_TRANSPORT));
  EXPECT_EQ(h.descriptor()->input_count, 0u);
  EXPECT_EQ(h.descriptor()->output_count, 0u);
  ASSERT_EQ(h.create_and_configure(), PEL_OK) << h.last_error();
  auto* t = static_cast<const pel_transport_t*>(h.extension(PEL_EXT_TRANSPORT));
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(h.extension("pelorus.ext.other/1"), nullptr);
  EXPECT_EQ(t->struct_size, sizeof(pel_transport_t));
  // Not active yet: every call says so instead of crashing.
  pel_qos_t q = qos(true, 0);
  uint32_t id = 0;
  EXPECT_EQ(t->open_writer(t, "a/b", "pelorus.test.Bytes/1", &q, &id), PEL_ERR_WRONG_STATE);
  EXPECT_NE(std::string(t->last_error(t)).find("not active"), std::string::npos);
  EXPECT_EQ(t->wait(t, 1000), PEL_ERR_WRONG_STATE);
  EXPECT_EQ(h.deactivate(), PEL_OK);  // deactivate without activate
  EXPECT_EQ(h.deactivate(), PEL_OK);
}

TEST(dds_Transport, InvalidTopicsTypesQosAndIds) {
  Peer a = make_peer("a");
  const pel_transport_t* t = a.t;
  pel_qos_t q = qos(true, 0);
  uint32_t id = 0;
  for (const char* bad : {"", "/pelorus/x", "pelorus//x", "pelorus/x/", "pelorus/a b"}) {
    EXPECT_EQ(t->open_writer(t, bad, "pelorus.test.Bytes/1", &q, &id), PEL_ERR_INVALID_ARGUMENT)
        << bad;
    EXPECT_NE(std::string(t->last_error(t)).find("topic"), std::string::npos) << t->last_error(t);
  }
  EXPECT_EQ(t->open_reader(t, "pelorus/x", "bad type", &q, &id), PEL_ERR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(t->last_error(t)).find("type 'bad type'"), std::string::npos)
      << t->last_error(t);
  pel_qos_t bad_rel = q;
  bad_rel.reliability = 7;
  EXPECT_EQ(t->open_reader(t, "pelorus/x", "pelorus.test.Bytes/1", &bad_rel, &id),
            PEL_ERR_INVALID_ARGUMENT);
  pel_qos_t small = q;
  small.struct_size = 8;
  EXPECT_EQ(t->open_reader(t, "pelorus/x", "pelorus.test.Bytes/1", &small, &id),
            PEL_ERR_INVALID_ARGUMENT);

  uint32_t w = 0, r = 0;
  ASSERT_EQ(t->open_writer(t, "pelorus/x", "pelorus.test.Bytes/1", &q, &w), PEL_OK)
      << t->last_error(t);
  ASSERT_EQ(t->open_reader(t, "pelorus/y", "pelorus.test.Bytes/1", &q, &r), PEL_OK);
  EXPECT_NE(w, r);
  // One participant cannot hold one topic with two types.
  EXPECT_EQ(t->open_reader(t, "pelorus/x", "pelorus.test.Bytes/2", &q, &id),
            PEL_ERR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(t->last_error(t)).find("already has topic"), std::string::npos);
  // Ids of the wrong kind or unknown.
  uint8_t b = 0;
  uint32_t n = 0;
  EXPECT_EQ(t->write(t, r, &b, 1), PEL_ERR_NOT_FOUND);
  EXPECT_EQ(t->write(t, 999, &b, 1), PEL_ERR_NOT_FOUND);
  EXPECT_EQ(t->write(t, w, nullptr, 5), PEL_ERR_INVALID_ARGUMENT);
  EXPECT_EQ(t->take(t, w, collect, nullptr, &n), PEL_ERR_NOT_FOUND);
  EXPECT_EQ(t->take(t, r, nullptr, nullptr, &n), PEL_ERR_INVALID_ARGUMENT);
  pel_endpoint_status_t s{};
  EXPECT_EQ(t->reader_status(t, w, &s), PEL_ERR_NOT_FOUND);
  EXPECT_EQ(t->writer_status(t, 0, &s), PEL_ERR_NOT_FOUND);
  EXPECT_NE(std::string(t->last_error(t)).find("no writer with id 0"), std::string::npos);
  // After deactivate the endpoints are gone and calls fail cleanly.
  EXPECT_EQ(a.host->deactivate(), PEL_OK);
  EXPECT_EQ(t->write(t, w, &b, 1), PEL_ERR_WRONG_STATE);
}

TEST(dds_Transport, ReliableInOrderAndIntactIncludingLargeSamples) {
  Peer a = make_peer("a"), b = make_peer("b");
  // '-' in a level, as in graph names like "vessel-network".
  const std::string topic_s = tp("pelorus/vessel-network/test/reliable");
  const char* topic = topic_s.c_str();
  pel_qos_t q = qos(true, 0, 2000000000);
  uint32_t w = 0, r = 0;
  ASSERT_EQ(a.t->open_writer(a.t, topic, "pelorus.test.Bytes/1", &q, &w), PEL_OK)
      << a.t->last_error(a.t);
  ASSERT_EQ(b.t->open_reader(b.t, topic, "pelorus.test.Bytes/1", &q, &r), PEL_OK)
      << b.t->last_error(b.t);
  wait_matched(a.t, w, b.t, r);

  constexpr uint32_t kCount = 1000;
  auto size_of = [](uint32_t i) -> size_t { return i % 5 == 0 ? 200000 : 4 + (i * 37) % 3000; };
  Collected got;
  for (uint32_t i = 0; i < kCount; ++i) {
    auto s = make_sample(i, size_of(i));
    ASSERT_EQ(a.t->write(a.t, w, s.data(), s.size()), PEL_OK) << i << ": " << a.t->last_error(a.t);
    // Drain as the host would between steps, so the reader never holds
    // everything at once.
    if (i % 50 == 49) take_into(b.t, r, got);
  }
  ASSERT_TRUE(eventually(
      [&] {
        b.t->wait(b.t, 20000000);
        take_into(b.t, r, got);
        return got.samples.size() >= kCount;
      },
      60.0))
      << "received " << got.samples.size() << " of " << kCount;
  ASSERT_EQ(got.samples.size(), kCount);
  for (uint32_t i = 0; i < kCount; ++i) {
    ASSERT_EQ(index_of(got.samples[i]), i) << "out of order at " << i;
    ASSERT_EQ(got.samples[i], make_sample(i, size_of(i))) << "corrupt sample " << i;
  }
  EXPECT_EQ(reader_status(b.t, r).samples_lost, 0u);
  // Empty samples are legal too.
  ASSERT_EQ(a.t->write(a.t, w, nullptr, 0), PEL_OK);
  Collected empty;
  ASSERT_TRUE(eventually([&] { return take_into(b.t, r, empty) > 0 || !empty.samples.empty(); }));
  EXPECT_TRUE(empty.samples[0].empty());
}

TEST(dds_Transport, DifferentTypeNameOnSameTopicDoesNotDeliver) {
  Peer a = make_peer("a"), b = make_peer("b");
  pel_qos_t q = qos(true, 0);
  uint32_t w1 = 0, w_probe = 0, r2 = 0, r_probe = 0;
  ASSERT_EQ(a.t->open_writer(a.t, tp("pelorus/t/tracks").c_str(), "pelorus.msg.Tracks/1", &q, &w1),
            PEL_OK);
  ASSERT_EQ(b.t->open_reader(b.t, tp("pelorus/t/tracks").c_str(), "pelorus.msg.Tracks/2", &q, &r2),
            PEL_OK);
  // A matching pair opened after the mismatched one proves discovery has
  // happened by the time its sample arrives.
  ASSERT_EQ(
      a.t->open_writer(a.t, tp("pelorus/t/probe").c_str(), "pelorus.msg.Tracks/1", &q, &w_probe),
      PEL_OK);
  ASSERT_EQ(
      b.t->open_reader(b.t, tp("pelorus/t/probe").c_str(), "pelorus.msg.Tracks/1", &q, &r_probe),
      PEL_OK);
  wait_matched(a.t, w_probe, b.t, r_probe);
  auto s = make_sample(1, 100);
  for (int i = 0; i < 5; ++i) ASSERT_EQ(a.t->write(a.t, w1, s.data(), s.size()), PEL_OK);
  ASSERT_EQ(a.t->write(a.t, w_probe, s.data(), s.size()), PEL_OK);
  Collected probe, wrong;
  ASSERT_TRUE(eventually([&] { return take_into(b.t, r_probe, probe) > 0; }));
  b.t->wait(b.t, 200000000);
  EXPECT_EQ(take_into(b.t, r2, wrong), 0u);
  EXPECT_EQ(reader_status(b.t, r2).matched, 0u);
  EXPECT_EQ(writer_status(a.t, w1).matched, 0u);
}

TEST(dds_Transport, BestEffortDeliversInOrder) {
  Peer a = make_peer("a"), b = make_peer("b");
  pel_qos_t q = qos(false, 16);
  uint32_t w = 0, r = 0;
  ASSERT_EQ(a.t->open_writer(a.t, tp("pelorus/t/be").c_str(), "pelorus.test.Bytes/1", &q, &w),
            PEL_OK);
  ASSERT_EQ(b.t->open_reader(b.t, tp("pelorus/t/be").c_str(), "pelorus.test.Bytes/1", &q, &r),
            PEL_OK);
  wait_matched(a.t, w, b.t, r);
  Collected got;
  for (uint32_t i = 0; i < 200; ++i) {
    auto s = make_sample(i, 1000);
    ASSERT_EQ(a.t->write(a.t, w, s.data(), s.size()), PEL_OK);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    take_into(b.t, r, got);
  }
  eventually(
      [&] {
        take_into(b.t, r, got);
        return got.samples.size() >= 200;
      },
      2.0);
  // Best effort may lose samples, but what arrives is intact and in order.
  ASSERT_GT(got.samples.size(), 0u);
  uint32_t prev = 0;
  for (size_t k = 0; k < got.samples.size(); ++k) {
    uint32_t i = index_of(got.samples[k]);
    if (k) {
      EXPECT_GT(i, prev);
    }
    EXPECT_EQ(got.samples[k], make_sample(i, 1000));
    prev = i;
  }
}

TEST(dds_Transport, WaitWakesOnDataAndReturnsWithoutIt) {
  Peer a = make_peer("a"), b = make_peer("b");
  pel_qos_t q = qos(true, 0);
  uint32_t w = 0, r = 0;
  ASSERT_EQ(a.t->open_writer(a.t, tp("pelorus/t/wait").c_str(), "pelorus.test.Bytes/1", &q, &w),
            PEL_OK);
  ASSERT_EQ(b.t->open_reader(b.t, tp("pelorus/t/wait").c_str(), "pelorus.test.Bytes/1", &q, &r),
            PEL_OK);
  wait_matched(a.t, w, b.t, r);
  Collected got;
  take_into(b.t, r, got);
  // No data: returns (after its timeout or spuriously), nothing to take.
  EXPECT_EQ(b.t->wait(b.t, 50000000), PEL_OK);
  EXPECT_EQ(b.t->wait(b.t, 0), PEL_OK);
  EXPECT_EQ(b.t->wait(b.t, -5), PEL_OK);
  EXPECT_EQ(take_into(b.t, r, got), 0u);

  // Data written by another thread while we block wakes us long before the
  // 30 s timeout.
  std::thread writer([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    auto s = make_sample(7, 10);
    a.t->write(a.t, w, s.data(), s.size());
  });
  auto t0 = Clock::now();
  uint32_t n = 0;
  while (n == 0 && Clock::now() - t0 < std::chrono::seconds(30)) {
    ASSERT_EQ(b.t->wait(b.t, 30000000000LL), PEL_OK);
    n = take_into(b.t, r, got);
  }
  double waited = std::chrono::duration<double>(Clock::now() - t0).count();
  writer.join();
  ASSERT_EQ(n, 1u);
  EXPECT_LT(waited, 25.0);
  EXPECT_EQ(index_of(got.samples.back()), 7u);
  // A sample that arrived before wait() is reported at once.
  auto s = make_sample(8, 10);
  ASSERT_EQ(a.t->write(a.t, w, s.data(), s.size()), PEL_OK);
  ASSERT_TRUE(eventually([&] {
    pel_endpoint_status_t st{};
    (void)st;
    return b.t->wait(b.t, 0) == PEL_OK && take_into(b.t, r, got) == 1;
  }));
}

TEST(dds_Transport, LivelinessLostOnShutdownAndOnKillThenRegained) {
  // Long enough that a loaded machine (ASan, parallel builds) never misses
  // an assertion by accident.
  const int64_t lease = 1000000000;  // 1 s
  const std::string topic_s = tp("pelorus/t/live");
  const char* topic = topic_s.c_str();
  Peer rd = make_peer("reader");
  pel_qos_t q = qos(true, 0, lease);
  uint32_t r = 0;
  ASSERT_EQ(rd.t->open_reader(rd.t, topic, "pelorus.test.Bytes/1", &q, &r), PEL_OK);

  // 1. Orderly shutdown of the writer's instance.
  {
    Peer wr = make_peer("writer1");
    uint32_t w = 0;
    ASSERT_EQ(wr.t->open_writer(wr.t, topic, "pelorus.test.Bytes/1", &q, &w), PEL_OK);
    ASSERT_TRUE(eventually([&] { return reader_status(rd.t, r).alive == 1; }));
    EXPECT_EQ(reader_status(rd.t, r).lost_events, 0u);
    ASSERT_EQ(wr.host->deactivate(), PEL_OK);
    wr.host->destroy();
  }
  ASSERT_TRUE(eventually([&] { return reader_status(rd.t, r).alive == 0; }));
  EXPECT_EQ(reader_status(rd.t, r).lost_events, 1u);

  // 2. A writer in a process that is killed: nobody says goodbye, only the
  //    lease notices. matched stays 1 until the participant lease (10 s)
  //    runs out, so alive == 0 with matched == 1 is the liveliness path.
  pid_t child = spawn_child_writer(test_domain(), topic, lease);
  ASSERT_GT(child, 0);
  bool up = eventually([&] { return reader_status(rd.t, r).alive == 1; }, 30.0);
  if (!up) kill(child, SIGKILL);
  ASSERT_TRUE(up) << "the child writer never became alive";
  ASSERT_EQ(kill(child, SIGKILL), 0);
  auto killed = Clock::now();
  int wstatus = 0;
  waitpid(child, &wstatus, 0);
  pel_endpoint_status_t st{};
  ASSERT_TRUE(eventually([&] {
    st = reader_status(rd.t, r);
    return st.alive == 0;
  }));
  double detect_s = std::chrono::duration<double>(Clock::now() - killed).count();
  EXPECT_EQ(st.matched, 1u) << "lost by unmatching, not by the liveliness lease";
  EXPECT_EQ(st.lost_events, 2u);
  std::printf("liveliness loss detected %.3f s after SIGKILL (lease 1 s)\n", detect_s);

  // 3. A new writer brings it back.
  Peer wr2 = make_peer("writer2");
  uint32_t w2 = 0;
  ASSERT_EQ(wr2.t->open_writer(wr2.t, topic, "pelorus.test.Bytes/1", &q, &w2), PEL_OK);
  ASSERT_TRUE(eventually([&] { return reader_status(rd.t, r).alive == 1; }));
  auto s = make_sample(3, 10);
  ASSERT_EQ(wr2.t->write(wr2.t, w2, s.data(), s.size()), PEL_OK);
  Collected got;
  ASSERT_TRUE(eventually([&] {
    take_into(rd.t, r, got);
    for (auto& g : got.samples)
      if (g == s) return true;
    return false;
  }));
  EXPECT_EQ(reader_status(rd.t, r).lost_events, 2u);
}

// A writer that publishes nothing keeps its reader's lease alive (the
// transport asserts for it), reliable or not.
TEST(dds_Transport, LeaseHeldWithoutData) {
  const int64_t lease = 800000000;  // 0.8 s
  Peer a = make_peer("a"), b = make_peer("b");
  uint32_t w[2] = {0, 0}, r[2] = {0, 0};
  for (int rel = 0; rel < 2; ++rel) {
    pel_qos_t q = qos(rel == 1, 4, lease);
    std::string topic = tp("pelorus/t/lease" + std::to_string(rel));
    ASSERT_EQ(a.t->open_writer(a.t, topic.c_str(), "pelorus.test.Bytes/1", &q, &w[rel]), PEL_OK);
    ASSERT_EQ(b.t->open_reader(b.t, topic.c_str(), "pelorus.test.Bytes/1", &q, &r[rel]), PEL_OK);
  }
  for (int rel = 0; rel < 2; ++rel)
    ASSERT_TRUE(eventually([&] { return reader_status(b.t, r[rel]).alive == 1; })) << rel;
  // Three leases without a sample.
  std::this_thread::sleep_for(std::chrono::milliseconds(2400));
  for (int rel = 0; rel < 2; ++rel) {
    auto st = reader_status(b.t, r[rel]);
    EXPECT_EQ(st.alive, 1u) << (rel ? "reliable" : "best effort");
    EXPECT_EQ(st.lost_events, 0u) << (rel ? "reliable" : "best effort");
  }
}

// A 100 ms deadline and a writer that stops after one sample: both ends
// count missed periods; a writer that keeps to the deadline would not.
TEST(dds_Transport, DeadlineMissesCounted) {
  Peer a = make_peer("a"), b = make_peer("b");
  pel_qos_t q = qos(true, 0, 0, 100000000);
  uint32_t w = 0, r = 0;
  ASSERT_EQ(a.t->open_writer(a.t, tp("pelorus/t/deadline").c_str(), "pelorus.test.Bytes/1", &q, &w),
            PEL_OK);
  ASSERT_EQ(b.t->open_reader(b.t, tp("pelorus/t/deadline").c_str(), "pelorus.test.Bytes/1", &q, &r),
            PEL_OK);
  wait_matched(a.t, w, b.t, r);
  auto s = make_sample(1, 10);
  ASSERT_EQ(a.t->write(a.t, w, s.data(), s.size()), PEL_OK);
  Collected got;
  ASSERT_TRUE(eventually([&] { return take_into(b.t, r, got) > 0 || !got.samples.empty(); }));
  EXPECT_TRUE(eventually([&] { return reader_status(b.t, r).deadline_missed >= 2; }));
  EXPECT_TRUE(eventually([&] { return writer_status(a.t, w).deadline_missed >= 2; }));
}

// The host's control topics (e.g. the shared clock) have a writer and a
// reader in every process: each reader gets every process' samples,
// including its own instance's.
TEST(dds_Transport, WriterAndReaderOfOneTopicInEachInstance) {
  Peer a = make_peer("a"), b = make_peer("b");
  pel_qos_t q = qos(true, 0);
  const std::string topic_s = tp("pelorus/g/_clock");
  const char* topic = topic_s.c_str();
  uint32_t aw = 0, ar = 0, bw = 0, br = 0;
  ASSERT_EQ(a.t->open_writer(a.t, topic, "pelorus.Clock/1", &q, &aw), PEL_OK);
  ASSERT_EQ(a.t->open_reader(a.t, topic, "pelorus.Clock/1", &q, &ar), PEL_OK);
  ASSERT_EQ(b.t->open_writer(b.t, topic, "pelorus.Clock/1", &q, &bw), PEL_OK);
  ASSERT_EQ(b.t->open_reader(b.t, topic, "pelorus.Clock/1", &q, &br), PEL_OK);
  ASSERT_TRUE(eventually(
      [&] { return writer_status(a.t, aw).matched == 2 && writer_status(b.t, bw).matched == 2; }));
  auto sa = make_sample(1, 40), sb = make_sample(2, 40);
  ASSERT_EQ(a.t->write(a.t, aw, sa.data(), sa.size()), PEL_OK);
  ASSERT_EQ(b.t->write(b.t, bw, sb.data(), sb.size()), PEL_OK);
  Collected at_a, at_b;
  ASSERT_TRUE(eventually([&] {
    take_into(a.t, ar, at_a);
    take_into(b.t, br, at_b);
    return at_a.samples.size() >= 2 && at_b.samples.size() >= 2;
  }));
  for (auto* c : {&at_a, &at_b}) {
    ASSERT_EQ(c->samples.size(), 2u);
    std::vector<uint32_t> ids = {index_of(c->samples[0]), index_of(c->samples[1])};
    std::sort(ids.begin(), ids.end());
    EXPECT_EQ(ids, (std::vector<uint32_t>{1, 2}));
  }
}

TEST(dds_Transport, SharedMemoryTransportDelivers) {
  Peer a = make_peer("a", "shm"), b = make_peer("b", "shm");
  pel_qos_t q = qos(true, 0);
  uint32_t w = 0, r = 0;
  ASSERT_EQ(a.t->open_writer(a.t, tp("pelorus/t/shm").c_str(), "pelorus.test.Bytes/1", &q, &w),
            PEL_OK);
  ASSERT_EQ(b.t->open_reader(b.t, tp("pelorus/t/shm").c_str(), "pelorus.test.Bytes/1", &q, &r),
            PEL_OK);
  wait_matched(a.t, w, b.t, r);
  for (uint32_t i = 0; i < 20; ++i) {
    auto s = make_sample(i, i % 4 == 0 ? 100000 : 500);
    ASSERT_EQ(a.t->write(a.t, w, s.data(), s.size()), PEL_OK) << a.t->last_error(a.t);
  }
  Collected got;
  ASSERT_TRUE(eventually([&] {
    take_into(b.t, r, got);
    return got.samples.size() >= 20;
  }));
  ASSERT_EQ(got.samples.size(), 20u);
  for (uint32_t i = 0; i < 20; ++i)
    EXPECT_EQ(got.samples[i], make_sample(i, i % 4 == 0 ? 100000 : 500)) << i;
}

}  // namespace
