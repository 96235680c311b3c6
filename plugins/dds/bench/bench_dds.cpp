// bench_dds: cost of carrying one connection over DDS instead of in-process.
//
// Two org.pelorus.dds instances (two DomainParticipants, loaded from the
// built module through the same pel_transport_t table the host uses) in this
// process, talking over UDP on loopback or over shared memory; Fast DDS' own
// in-process shortcut is off, so the bytes really go through the transport.
// The baseline is what the host does for an in-process connection: copy the
// serialised message into a queue and hand it to the subscriber.
//
// Messages, at their serialised size ("pelorus-c": struct padded to 8, then
// each span padded to 8):
//   tracks100: pelorus.msg.Tracks/1 with 100 tracks.
//   spokes32:  pelorus.msg.RadarSpokes/1, one Simrad 4G frame of 32 spokes of
//              1024 samples, the batch the radar nodes publish. A 4G sends
//              2048 spokes per 2.8 s revolution = 731 spokes/s = 22.9 frames/s.
//
// Latency = round trip / 2 (ping on one topic, pong on another, the same
// thread waiting with wait()+take()), median and p99 over the iterations.
// Throughput = one writer streaming to one reader (reliable, keep all).
// Counters x_inproc compare with the baseline of the same message measured
// in the same run; x_4g_rate is frames/s over the 4G's 22.9 frames/s.
#include <benchmark/benchmark.h>
#include <pelorus/abi/msg/radar.h>
#include <pelorus/abi/msg/tracks.h>
#include <pelorus/abi/transport.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <deque>
#include <map>
#include <memory>
#include <pelorus/sdk/testing.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;
using pelorus::testing::FakeHost;

constexpr size_t pad8(size_t n) {
  return (n + 7) / 8 * 8;
}

constexpr size_t kTracksBytes = pad8(sizeof(pel_tracks_t)) + pad8(100 * sizeof(pel_track_t));
constexpr size_t kSpokesBytes =
    pad8(sizeof(pel_radar_spokes_t)) + pad8(32 * sizeof(pel_radar_spoke_t)) + pad8(32 * 1024);
constexpr double k4gFramesPerS = 2048.0 / 2.8 / 32.0;

std::vector<uint8_t> message_bytes(size_t size) {
  std::vector<uint8_t> v(size);
  for (size_t i = 0; i < size; ++i) v[i] = uint8_t(i * 131 + 7);
  return v;
}

struct Peer {
  std::unique_ptr<FakeHost> host;
  const pel_transport_t* t = nullptr;
};

Peer make_peer(const std::string& name, const std::string& transport) {
  Peer p;
  p.host = std::make_unique<FakeHost>(DDS_PLUGIN, "org.pelorus.dds", name);
  p.host->set("domain_id", std::to_string(1 + getpid() % 200));
  p.host->set("transport", "\"" + transport + "\"");
  if (transport == "udp") p.host->set("peers", "\"127.0.0.1\"");
  if (p.host->create_and_configure() != PEL_OK || p.host->activate() != PEL_OK)
    throw std::runtime_error("dds: " + p.host->last_error());
  p.t = static_cast<const pel_transport_t*>(p.host->extension(PEL_EXT_TRANSPORT));
  return p;
}

// One pair of participants per transport kind, shared by the benchmarks.
struct Pair {
  Peer a, b;
  int next_topic = 0;
};
std::map<std::string, std::unique_ptr<Pair>> g_pairs;
Pair& pair_for(const std::string& kind) {
  auto& p = g_pairs[kind];
  if (!p) {
    p = std::make_unique<Pair>();
    p->a = make_peer("bench-a-" + kind, kind);
    p->b = make_peer("bench-b-" + kind, kind);
  }
  return *p;
}

pel_qos_t host_default_qos() {  // the host's default for a cross-process connection
  pel_qos_t q{};
  q.struct_size = sizeof q;
  q.reliability = PEL_QOS_RELIABLE;
  q.history_depth = 0;
  q.liveliness_lease_ns = 2000000000;
  return q;
}

uint32_t open(const pel_transport_t* t, bool writer, const std::string& topic) {
  pel_qos_t q = host_default_qos();
  uint32_t id = 0;
  pel_status_t st = writer ? t->open_writer(t, topic.c_str(), "pelorus.bench.Bytes/1", &q, &id)
                           : t->open_reader(t, topic.c_str(), "pelorus.bench.Bytes/1", &q, &id);
  if (st != PEL_OK) throw std::runtime_error(t->last_error(t));
  return id;
}

void wait_matched(const pel_transport_t* wt, uint32_t w) {
  auto end = Clock::now() + std::chrono::seconds(20);
  while (Clock::now() < end) {
    pel_endpoint_status_t s{};
    s.struct_size = sizeof s;
    wt->writer_status(wt, w, &s);
    if (s.matched > 0) return;
    wt->wait(wt, 10000000);
  }
  throw std::runtime_error("no match");
}

struct Sink {
  uint64_t count = 0;
  uint64_t bytes = 0;
};
void sink(void* user, const void*, size_t size) {
  auto* s = static_cast<Sink*>(user);
  s->count++;
  s->bytes += size;
}

// Blocks until `r` has produced `n` more samples.
void receive(const pel_transport_t* t, uint32_t r, Sink& s, uint64_t target) {
  while (s.count < target) {
    uint32_t n = 0;
    t->take(t, r, sink, &s, &n);
    if (s.count >= target) break;
    t->wait(t, 100000000);
  }
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, size_t(q * double(v.size())))];
}

// Baselines of this run, for the ratios.
std::map<std::string, double> g_base_latency_us, g_base_throughput_mps;

size_t size_of(int msg) {
  return msg == 0 ? kTracksBytes : kSpokesBytes;
}
const char* name_of(int msg) {
  return msg == 0 ? "tracks100" : "spokes32";
}

// ---- in-process baseline: the host's publish copy into a queue + delivery
void BM_InProcess_Latency(benchmark::State& state) {
  const int msg = int(state.range(0));
  auto src = message_bytes(size_of(msg));
  std::deque<std::vector<uint8_t>> queue;
  std::vector<double> lat;
  volatile uint8_t seen = 0;
  for (auto _ : state) {
    auto t0 = Clock::now();
    queue.emplace_back(src.begin(), src.end());  // publish: deep copy
    std::vector<uint8_t> m = std::move(queue.front());
    queue.pop_front();
    seen = seen + m[m.size() / 2];  // deliver: the subscriber reads it
    lat.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
  }
  double med = quantile(lat, 0.5);
  g_base_latency_us[name_of(msg)] = med;
  state.counters["bytes"] = double(src.size());
  state.counters["median_us"] = med;
  state.counters["p99_us"] = quantile(lat, 0.99);
  state.SetLabel(name_of(msg));
}

void BM_InProcess_Throughput(benchmark::State& state) {
  const int msg = int(state.range(0));
  auto src = message_bytes(size_of(msg));
  std::deque<std::vector<uint8_t>> queue;
  uint64_t n = 0, sum = 0;
  auto t0 = Clock::now();
  for (auto _ : state) {
    queue.emplace_back(src.begin(), src.end());
    sum += queue.front()[sum % src.size()];
    queue.pop_front();
    ++n;
  }
  benchmark::DoNotOptimize(sum);
  double s = std::chrono::duration<double>(Clock::now() - t0).count();
  double mps = double(n) / s;
  g_base_throughput_mps[name_of(msg)] = mps;
  state.SetBytesProcessed(int64_t(n * src.size()));
  state.counters["msgs_per_s"] = mps;
  if (msg == 1) state.counters["x_4g_rate"] = mps / k4gFramesPerS;
  state.SetLabel(name_of(msg));
}

// ---- DDS
void BM_Dds_Latency(benchmark::State& state, std::string kind) {
  const int msg = int(state.range(0));
  Pair& p = pair_for(kind);
  std::string base = "pelorus/bench/lat" + std::to_string(p.next_topic++);
  uint32_t ping_w = open(p.a.t, true, base + "/ping"), ping_r = open(p.b.t, false, base + "/ping");
  uint32_t pong_w = open(p.b.t, true, base + "/pong"), pong_r = open(p.a.t, false, base + "/pong");
  wait_matched(p.a.t, ping_w);
  wait_matched(p.b.t, pong_w);
  auto src = message_bytes(size_of(msg));
  Sink at_b, at_a;
  std::vector<double> lat;
  for (auto _ : state) {
    auto t0 = Clock::now();
    p.a.t->write(p.a.t, ping_w, src.data(), src.size());
    receive(p.b.t, ping_r, at_b, at_b.count + 1);
    p.b.t->write(p.b.t, pong_w, src.data(), src.size());
    receive(p.a.t, pong_r, at_a, at_a.count + 1);
    lat.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / 2);
  }
  double med = quantile(lat, 0.5);
  state.counters["bytes"] = double(src.size());
  state.counters["median_us"] = med;
  state.counters["p99_us"] = quantile(lat, 0.99);
  if (g_base_latency_us.count(name_of(msg)))
    state.counters["x_inproc"] = med / g_base_latency_us[name_of(msg)];
  state.SetLabel(std::string(name_of(msg)) + " over " + kind);
}

void BM_Dds_Throughput(benchmark::State& state, std::string kind) {
  const int msg = int(state.range(0));
  Pair& p = pair_for(kind);
  std::string topic = "pelorus/bench/thr" + std::to_string(p.next_topic++);
  uint32_t w = open(p.a.t, true, topic), r = open(p.b.t, false, topic);
  wait_matched(p.a.t, w);
  auto src = message_bytes(size_of(msg));
  Sink got;
  uint64_t sent = 0;
  uint64_t write_failures = 0;
  auto t0 = Clock::now();
  for (auto _ : state) {
    if (p.a.t->write(p.a.t, w, src.data(), src.size()) == PEL_OK) {
      ++sent;
    } else {
      ++write_failures;
    }
    // The host drains its readers every step; do it every 16 samples.
    if (sent % 16 == 0) {
      uint32_t n = 0;
      p.b.t->take(p.b.t, r, sink, &got, &n);
    }
  }
  receive(p.b.t, r, got, sent);
  double s = std::chrono::duration<double>(Clock::now() - t0).count();
  double mps = double(got.count) / s;
  state.SetBytesProcessed(int64_t(got.bytes));
  state.counters["msgs_per_s"] = mps;
  state.counters["write_failures"] = double(write_failures);
  if (g_base_throughput_mps.count(name_of(msg)))
    state.counters["x_inproc"] = mps / g_base_throughput_mps[name_of(msg)];
  if (msg == 1) state.counters["x_4g_rate"] = mps / k4gFramesPerS;
  state.SetLabel(std::string(name_of(msg)) + " over " + kind);
}

// Baselines first: the DDS benchmarks divide by them.
BENCHMARK(BM_InProcess_Latency)->Arg(0)->Arg(1)->Iterations(20000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_InProcess_Throughput)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_Dds_Latency, udp, std::string("udp"))
    ->Arg(0)
    ->Arg(1)
    ->Iterations(2000)
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_Dds_Latency, shm, std::string("shm"))
    ->Arg(0)
    ->Arg(1)
    ->Iterations(2000)
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_Dds_Throughput, udp, std::string("udp"))
    ->Arg(0)
    ->Arg(1)
    ->Iterations(5000)
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_Dds_Throughput, shm, std::string("shm"))
    ->Arg(0)
    ->Arg(1)
    ->Iterations(5000)
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  // Participants go before Fast DDS' own statics do.
  g_pairs.clear();
  benchmark::Shutdown();
  return 0;
}
