#include "runtime.hpp"

#include <fnmatch.h>
#include <pelorus/abi/messages.h>
#include <pelorus/abi/transport.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <deque>
#include <filesystem>
#include <functional>
#include <optional>
#include <random>
#include <set>
#include <thread>

#include "foxglove.hpp"
#include "foxglove_ws.hpp"
#include "mcap.hpp"
#include "schema.hpp"

namespace pelorus::host {

std::atomic<bool> g_stop_requested{false};
std::atomic<const char*> g_current_node{nullptr};
std::atomic<const char*> g_current_call{nullptr};
std::atomic<bool> g_running{false};

namespace {

uint64_t splitmix(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}
uint64_t fnv1a(const std::string& s) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

struct Runtime;

struct Delivery {
  size_t node;
  uint32_t port;
  std::shared_ptr<const MessageBuffer> msg;
};

struct OutputRoute {
  const Schema* schema = nullptr;
  std::vector<std::pair<size_t, uint32_t>> direct, delayed;
  std::vector<size_t> remote;  // indices into Runtime::writers
  uint16_t channel = 0;
  uint32_t sequence = 0;
  bool recorded = false;
};

struct NodeRt {
  ResolvedNode* spec = nullptr;
  pel_host_t host{};
  Runtime* rt = nullptr;
  size_t index = 0;
  const pel_plugin_t* inst = nullptr;
  std::shared_ptr<spdlog::logger> log;
  std::vector<OutputRoute> outputs;
  std::vector<int> input_connected;
  std::vector<int> local_inputs;  // per input port: connections from nodes of this process
  bool local = true;              // runs in this process
  bool active = false;
  int64_t period_ns = 0;
  int64_t next_due = 0;
  uint64_t ticks = 0;
  uint64_t periodic_steps = 0;
  uint64_t published = 0, received = 0, errors = 0;
  std::string publish_error;  // a publish the host refused during the current call
};

// Names the node and call in progress, so that a second SIGINT while a plugin
// hangs can say where (the handler reads the two pointers), and so that a
// publish through another node's host table is seen for what it is.
thread_local NodeRt* g_calling = nullptr;
struct CallScope {
  CallScope(NodeRt& n, const char* call);
  ~CallScope() {
    g_calling = nullptr;
    g_current_node.store(nullptr);
    g_current_call.store(nullptr);
  }
};

CallScope::CallScope(NodeRt& n, const char* call) {
  g_calling = &n;
  g_current_node.store(n.spec->name.c_str());
  g_current_call.store(call);
}

// A connection whose source runs here and whose destination runs elsewhere.
struct RemoteWriter {
  size_t conn = 0;  // index into Graph::connections
  uint32_t id = 0;  // transport writer id
  uint64_t written = 0;
};

// A connection whose destination runs here and whose source runs elsewhere.
struct RemoteReader {
  size_t conn = 0;
  uint32_t id = 0;
  size_t to_node = 0;
  uint32_t to_port = 0;
  size_t from_process = 0;
  const Schema* schema = nullptr;
  // Taken from the transport, deserialised, not yet delivered (null = malformed).
  struct Pending {
    std::shared_ptr<const MessageBuffer> msg;
    size_t size = 0;
    std::string error;
  };
  std::deque<Pending> pending;
  uint64_t taken = 0, delivered = 0, malformed = 0;
  // Until a publisher is first seen the link is "unknown" (a peer may start
  // later) and the input still counts as connected; only a loss after that is
  // reported.
  enum class Link { kUnknown, kUp, kLost } link = Link::kUnknown;
  uint64_t lost_events = 0, deadline_missed = 0, samples_lost = 0;
};

// A recorded message to be delivered again (open-loop replay).
struct Played {
  int64_t time_ns;  // recorded log time = graph time of the original publish
  size_t route;     // index into Graph::play
  std::shared_ptr<const MessageBuffer> msg;
};

// Why a run ends. The control flow goes by this; stop_reason is the text for the log.
enum class StopCause {
  kNone,
  kRequested,        // a node called request_stop()
  kInterrupted,      // SIGINT/SIGTERM
  kNodeFailed,       // a call failed under on_error: stop
  kNonFinite,        // a node published a non-finite state
  kRecordingFailed,  // a write to the recording failed
  kMessageFlood,     // too many messages in one tick
  kEndOfPlayback,
  kNoPeriodicNode,
  kDuration,
  kPeer  // another process of a distributed run stopped, ended or went silent
};

struct Runtime {
  Graph& g;
  std::deque<NodeRt> nodes;
  std::deque<Delivery> queue;
  std::vector<Delivery> delayed;
  McapWriter rec;
  bool recording = false;
  std::unique_ptr<FoxgloveServer> ws;    // --foxglove-ws: live clients (outlives the views)
  std::unique_ptr<FoxgloveViews> views;  // record_views: Foxglove channels beside the raw ones
  bool wall = false;
  int64_t now = 0;         // scheduler time, ns since start
  int64_t wall_epoch = 0;  // wall clock at start, ns since the Unix epoch
  uint64_t seed = 1;
  bool stop = false;
  std::string stop_reason;
  StopCause cause = StopCause::kNone;  // why the run stops (stop_reason says it in words)
  int failure = 0;                     // exit code if a node failed
  uint64_t delivered = 0;
  // distributed runs
  const pel_transport_t* tp = nullptr;
  std::vector<RemoteWriter> writers;
  std::vector<RemoteReader> readers;
  bool wrote_remote = false;  // during the current tick
  bool lockstep = false;
  std::vector<Played> played;  // in delivery order
  size_t play_next = 0;
  uint16_t link_channel = 0;
  uint32_t link_sequence = 0;
  explicit Runtime(Graph& gr) : g(gr) {}

  int64_t clock_now() const { return wall ? wall_epoch + now : now; }

  // The first failed write ends the run: a recording with a hole is worse than none.
  void recording_failed() {
    if (failure == kExitRuntime && cause == StopCause::kRecordingFailed) return;
    spdlog::error("recording: {}", rec.error());
    stop = true;
    failure = kExitRuntime;
    cause = StopCause::kRecordingFailed;
    stop_reason = "recording failed: " + rec.error();
  }

  // Applies a node's error policy after a failed call. Returns false if the node is now inactive.
  bool handle(NodeRt& n, pel_status_t st, const char* what) {
    std::string reason;
    if (st == PEL_OK) {
      if (n.publish_error.empty()) return true;
      // The call "succeeded" but a publish was refused (a raw-ABI plugin ignoring the status).
      st = PEL_ERR_INVALID_ARGUMENT;
      reason = n.publish_error;
    } else {
      reason = n.inst->last_error ? n.inst->last_error(n.inst) : "";
    }
    n.publish_error.clear();
    n.errors++;
    n.log->error("{} failed (status {}): {}", what, int(st), reason);
    const OnError pol = n.spec->on_error;
    if (pol == OnError::kStop) {
      stop = true;
      if (!failure) {
        stop_reason = "node '" + n.spec->name + "' " + what + " failed: " + reason;
        cause = StopCause::kNodeFailed;
      }
      failure = kExitRuntime;
      return false;
    }
    // A fatal status ends the node even under `continue`: it said it is unusable.
    if (st == PEL_ERR_FATAL || pol == OnError::kDeactivate) {
      if (st == PEL_ERR_FATAL)
        n.log->error("fatal error: node deactivated");
      else
        n.log->warn("deactivated after the error (on_error: deactivate)");
      n.active = false;
      return false;
    }
    return true;  // continue
  }

  void drain() {
    size_t guard = 0;
    while (!queue.empty() && !failure) {  // a stop request still finishes the tick
      Delivery d = std::move(queue.front());
      queue.pop_front();
      if (++guard > 10'000'000) {
        stop = true;
        failure = kExitRuntime;
        stop_reason = "more than 10 million messages in one tick (a loop of triggered nodes?)";
        cause = StopCause::kMessageFlood;
        return;
      }
      NodeRt& n = nodes[d.node];
      if (!n.active) continue;
      n.received++;
      delivered++;
      pel_status_t st;
      {
        CallScope in(n, "on_input");
        st = n.inst->on_input(n.inst, d.port, d.msg->view());
      }
      if (!handle(n, st, "on_input")) continue;
      if (int(d.port) == n.spec->trigger_port) {
        n.ticks++;
        {
          CallScope in(n, "step");
          st = n.inst->step(n.inst, clock_now());
        }
        handle(n, st, "step");
      }
    }
  }
};

// A vessel state that is not finite poisons everything downstream (and scores
// as "no collision"): the host refuses it from any node, as a failed publish.
std::string check_physical_state(const Schema& schema, const void* msg) {
  auto finite = [](std::initializer_list<double> v) {
    for (double x : v)
      if (!std::isfinite(x)) return false;
    return true;
  };
  if (schema.name == "pelorus.msg.NavState") {
    pel_nav_state_t m;
    std::memcpy(&m, msg, sizeof m);
    if ((m.valid & PEL_NAV_VALID_POSITION) && !finite({m.north_m, m.east_m}))
      return "non-finite position";
    if ((m.valid & PEL_NAV_VALID_HEADING) && !finite({m.heading_rad})) return "non-finite heading";
    if ((m.valid & PEL_NAV_VALID_VELOCITY) &&
        !finite({m.surge_mps, m.sway_mps, m.yaw_rate_radps, m.course_rad, m.speed_mps}))
      return "non-finite velocity";
  } else if (schema.name == "pelorus.msg.GroundTruth") {
    pel_ground_truth_t m;
    std::memcpy(&m, msg, sizeof m);
    for (uint32_t i = 0; i < m.vessels.count; ++i) {
      pel_vessel_truth_t v;
      std::memcpy(&v, static_cast<const uint8_t*>(m.vessels.data) + size_t(i) * m.vessels.stride,
                  sizeof v);
      if (!finite({v.north_m, v.east_m, v.heading_rad, v.course_rad, v.speed_mps, v.v_north_mps,
                   v.v_east_mps, v.yaw_rate_radps}))
        return "non-finite state of vessel " + std::to_string(v.id);
    }
  }
  return {};
}

// ---- host services (C callbacks) --------------------------------------------
NodeRt& self(const pel_host_t* h) {
  return *static_cast<NodeRt*>(h->host_data);
}

void h_log(const pel_host_t* h, pel_log_level_t level, const char* msg) {
  auto& n = self(h);
  auto lvl = spdlog::level::info;
  switch (level) {
    case PEL_LOG_TRACE:
      lvl = spdlog::level::trace;
      break;
    case PEL_LOG_DEBUG:
      lvl = spdlog::level::debug;
      break;
    case PEL_LOG_INFO:
      lvl = spdlog::level::info;
      break;
    case PEL_LOG_WARN:
      lvl = spdlog::level::warn;
      break;
    case PEL_LOG_ERROR:
      lvl = spdlog::level::err;
      break;
  }
  n.log->log(lvl, "{}", msg ? msg : "");
}
int64_t h_now(const pel_host_t* h) {
  return self(h).rt->clock_now();
}
uint64_t h_seed(const pel_host_t* h) {
  auto& n = self(h);
  return splitmix(n.rt->seed ^ fnv1a(n.spec->name));
}
void h_request_stop(const pel_host_t* h, const char* reason) {
  auto& n = self(h);
  if (!n.rt->stop) {
    n.rt->stop = true;
    n.rt->stop_reason = "node '" + n.spec->name + "' requested stop: " + (reason ? reason : "");
    n.rt->cause = StopCause::kRequested;
  }
}
int h_input_connected(const pel_host_t* h, uint32_t port) {
  auto& n = self(h);
  return port < n.input_connected.size() ? n.input_connected[port] : 0;
}
pel_status_t h_get_param(const pel_host_t* h, const char* name, pel_param_value_t* out) {
  auto& n = self(h);
  if (!name || !out || out->struct_size == 0) return PEL_ERR_INVALID_ARGUMENT;
  const auto* d = n.spec->plugin->desc;
  for (uint32_t i = 0; i < d->param_count; ++i)
    if (std::strcmp(d->params[i].name, name) == 0) {
      // No more than the caller's struct holds (an older plugin's is smaller).
      const uint32_t size = std::min<uint32_t>(out->struct_size, sizeof(pel_param_value_t));
      std::memcpy(out, &n.spec->params[i], size);
      out->struct_size = size;
      return PEL_OK;
    }
  return PEL_ERR_NOT_FOUND;
}
int h_log_enabled(const pel_host_t* h, pel_log_level_t level) {
  static constexpr spdlog::level::level_enum kLevels[] = {spdlog::level::trace,
                                                          spdlog::level::debug, spdlog::level::info,
                                                          spdlog::level::warn, spdlog::level::err};
  const int i = std::clamp(int(level), 0, 4);
  return self(h).log->should_log(kLevels[i]) ? 1 : 0;
}
// Host services added after 1.0 are extensions: the host table keeps its layout.
const void* h_get_extension(const pel_host_t* h, const char* id) {
  (void)h;
  static const pel_host_log_t kLog = {sizeof(pel_host_log_t), h_log_enabled, h_log};
  if (id && std::strcmp(id, PEL_HOST_EXT_LOG) == 0) return &kLog;
  return nullptr;
}
// A refused publish: logged, and kept (the first of a call) so that the node's
// on_error policy applies even if the plugin ignores the status.
pel_status_t refuse_publish(NodeRt& n, const std::string& why) {
  n.log->error("{}", why);
  if (n.publish_error.empty()) n.publish_error = why;
  return PEL_ERR_INVALID_ARGUMENT;
}

pel_status_t h_publish(const pel_host_t* h, uint32_t port, const void* msg) {
  auto& n = self(h);
  Runtime& rt = *n.rt;
  // A raw-ABI plugin may keep another instance's table: it would publish on
  // a port it does not own, under that node's name.
  if (g_calling && g_calling != &n)
    return refuse_publish(*g_calling, "publish through the host table of node '" + n.spec->name +
                                          "' (a node publishes only on its own outputs)");
  if (port >= n.outputs.size())
    return refuse_publish(n, "publish on output index " + std::to_string(port) +
                                 " but the plugin declares " + std::to_string(n.outputs.size()) +
                                 " outputs");
  OutputRoute& out = n.outputs[port];
  if (!out.schema) return PEL_ERR_UNSUPPORTED;
  std::string err = validate_message(*out.schema, msg);
  if (err.empty()) {
    err = check_physical_state(*out.schema, msg);
    if (!err.empty()) {
      // Not a policy matter: a run whose physics broke down has no valid result.
      err += " at t = " + fmt::format("{:.3f}", double(rt.now) * 1e-9) + " s";
      n.log->error("output '{}' ({}): {}", n.spec->plugin->desc->outputs[port].name,
                   out.schema->name, err);
      if (!rt.failure) {
        rt.stop = true;
        rt.failure = kExitRuntime;
        rt.stop_reason = "node '" + n.spec->name + "' published a " + err;
        rt.cause = StopCause::kNonFinite;
      }
      return PEL_ERR_INVALID_ARGUMENT;
    }
  }
  if (!err.empty())
    return refuse_publish(n, "malformed message on output '" +
                                 std::string(n.spec->plugin->desc->outputs[port].name) + "' (" +
                                 out.schema->name + "): " + err);
  n.published++;
  if (rt.views)  // every output, also those left out of the raw recording (spokes)
    rt.views->on_message(uint32_t(n.index << 16 | port), out.schema->name, msg,
                         uint64_t(rt.clock_now()));
  if (!out.recorded && out.direct.empty() && out.delayed.empty() && out.remote.empty())
    return PEL_OK;
  auto buf = std::make_shared<MessageBuffer>();
  // One copy per publish: recorded as is, then its spans are pointed into it
  // for every subscriber.
  serialise_into(*out.schema, msg, *buf);
  if (out.recorded) {
    pel_header_t hd;
    std::memcpy(&hd, msg, sizeof hd);
    if (!rt.rec.write_message(out.channel, out.sequence++, uint64_t(rt.clock_now()),
                              uint64_t(hd.stamp_ns), buf->bytes(), buf->size))
      rt.recording_failed();
  }
  for (size_t w : out.remote) {
    RemoteWriter& rw = rt.writers[w];
    // Only samples handed over count: a lockstep peer waits for each of them.
    if (rt.tp->write(rt.tp, rw.id, buf->bytes(), buf->size) == PEL_OK) {
      rw.written++;
      rt.wrote_remote = true;
    } else if (rt.lockstep) {
      // The peer would wait for this sample: a lockstep run cannot go on without it.
      n.log->error("transport write on {} failed: {}", rt.g.connections[rw.conn].topic,
                   rt.tp->last_error(rt.tp));
      rt.failure = kExitRuntime;
      rt.stop = true;
      rt.stop_reason = "a write on " + rt.g.connections[rw.conn].text + " failed";
    } else {
      n.log->warn("transport write on {} failed: {}", rt.g.connections[rw.conn].topic,
                  rt.tp->last_error(rt.tp));
    }
  }
  patch_spans(*out.schema, *buf, nullptr);  // cannot fail: the host laid the buffer out
  std::shared_ptr<const MessageBuffer> cbuf = buf;
  for (auto [node, p] : out.direct) rt.queue.push_back({node, p, cbuf});
  for (auto [node, p] : out.delayed) rt.delayed.push_back({node, p, cbuf});
  return PEL_OK;
}

// ---- distributed runs: control messages of the shared clock ------------------
//
// One reliable keep-all control topic per graph carries, per process:
//   HELLO (start-up handshake: graph hash and the set of peers seen),
//   DONE  (end of tick k: the proposed next time, a stop request, and for each
//          connection it writes the cumulative number of samples written),
//   BYE   (the process ends outside the lockstep, e.g. interrupted).
// Every process takes the earliest proposal as the next tick and delivers on
// each remote connection exactly the samples counted in the DONE of tick k, so
// the interleaving never depends on network timing.
enum ClockKind : uint32_t { kHello = 1, kDone = 2, kBye = 3 };
constexpr uint32_t kClockMagic = 0x434C4550;  // "PELC"

struct ClockMsg {
  uint32_t kind = 0;
  uint32_t process = 0;
  uint64_t graph_hash = 0;
  uint64_t tick = 0;
  int64_t next = INT64_MAX;
  uint32_t stop = 0;
  uint32_t exit_code = 0;
  uint64_t seen_mask = 0;
  uint64_t instance = 0;  // random per process run: two runs claiming one process are refused
  std::vector<std::pair<uint32_t, uint64_t>> counts;  // (connection index, written)
  std::string reason;
};

template <class T>
void put(std::vector<uint8_t>& b, T v) {
  const auto* p = reinterpret_cast<const uint8_t*>(&v);
  b.insert(b.end(), p, p + sizeof v);
}
template <class T>
bool get(const uint8_t*& p, const uint8_t* end, T& v) {
  if (size_t(end - p) < sizeof v) return false;
  std::memcpy(&v, p, sizeof v);
  p += sizeof v;
  return true;
}

std::vector<uint8_t> encode(const ClockMsg& m) {
  std::vector<uint8_t> b;
  put(b, kClockMagic);
  put(b, m.kind);
  put(b, m.process);
  put(b, uint32_t(m.counts.size()));
  put(b, m.graph_hash);
  put(b, m.tick);
  put(b, m.next);
  put(b, m.stop);
  put(b, m.exit_code);
  put(b, m.seen_mask);
  put(b, m.instance);
  for (auto [c, n] : m.counts) {
    put(b, c);
    put(b, n);
  }
  put(b, uint32_t(m.reason.size()));
  b.insert(b.end(), m.reason.begin(), m.reason.end());
  return b;
}

bool decode(const uint8_t* p, size_t size, ClockMsg& m) {
  const uint8_t* end = p + size;
  uint32_t magic = 0, n = 0, rl = 0;
  if (!get(p, end, magic) || magic != kClockMagic) return false;
  if (!get(p, end, m.kind) || !get(p, end, m.process) || !get(p, end, n) ||
      !get(p, end, m.graph_hash) || !get(p, end, m.tick) || !get(p, end, m.next) ||
      !get(p, end, m.stop) || !get(p, end, m.exit_code) || !get(p, end, m.seen_mask) ||
      !get(p, end, m.instance))
    return false;
  if (m.kind < kHello || m.kind > kBye) return false;
  if (size_t(end - p) / (sizeof(uint32_t) + sizeof(uint64_t)) < n) return false;
  m.counts.resize(n);
  for (auto& [c, k] : m.counts)
    if (!get(p, end, c) || !get(p, end, k)) return false;
  if (!get(p, end, rl) || size_t(end - p) < rl) return false;
  m.reason.assign(reinterpret_cast<const char*>(p), rl);
  return true;
}

bool fs_same(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (std::filesystem::exists(a, ec) && std::filesystem::exists(b, ec))
    return std::filesystem::equivalent(a, b, ec);
  return std::filesystem::weakly_canonical(a, ec) == std::filesystem::weakly_canonical(b, ec);
}

int64_t ns_of(double s) {
  return s > 0 ? std::llround(s * 1e9) : 0;
}

pel_qos_t qos_of(const ConnectionQos& q) {
  pel_qos_t o{};
  o.struct_size = sizeof o;
  o.reliability = q.reliable ? PEL_QOS_RELIABLE : PEL_QOS_BEST_EFFORT;
  o.history_depth = q.history_depth;
  o.deadline_ns = ns_of(q.deadline_s);
  o.liveliness_lease_ns = ns_of(q.liveliness_s);
  return o;
}

// Moves everything the transport holds for each reader into its pending queue.
void take_all(Runtime& rt) {
  for (auto& r : rt.readers) {
    uint32_t count = 0;
    rt.tp->take(
        rt.tp, r.id,
        [](void* user, const void* data, size_t size) {
          // Deserialised straight from the transport's buffer: one copy per sample.
          auto* rr = static_cast<RemoteReader*>(user);
          auto buf = std::make_shared<MessageBuffer>();
          RemoteReader::Pending p;
          p.size = size;
          if (deserialise(*rr->schema, static_cast<const uint8_t*>(data), size, *buf, &p.error))
            p.msg = std::move(buf);
          rr->pending.push_back(std::move(p));
          rr->taken++;
        },
        &r, &count);
  }
}

// Queues up to `limit` pending samples of reader `r` for delivery.
void deliver_pending(Runtime& rt, RemoteReader& r, uint64_t limit) {
  while (!r.pending.empty() && r.delivered < limit) {
    RemoteReader::Pending p = std::move(r.pending.front());
    r.pending.pop_front();
    r.delivered++;
    if (!p.msg) {
      r.malformed++;
      rt.nodes[r.to_node].log->error("dropped a malformed sample from {} ({} bytes): {}",
                                     rt.g.connections[r.conn].topic, p.size, p.error);
      continue;
    }
    rt.queue.push_back({r.to_node, r.to_port, std::move(p.msg)});
  }
}

// Liveliness of remote publishers, as the subscribing node sees it: a lost
// link makes input_connected() report 0 for its port, is logged and recorded
// on /_pelorus/links; a returning publisher sets it back.
void update_links(Runtime& rt) {
  for (auto& r : rt.readers) {
    pel_endpoint_status_t st{};
    st.struct_size = sizeof st;
    if (rt.tp->reader_status(rt.tp, r.id, &st) != PEL_OK) continue;
    const bool alive = st.alive > 0;
    const auto& c = rt.g.connections[r.conn];
    std::string event;
    if (r.link == RemoteReader::Link::kUp && (!alive || st.lost_events > r.lost_events))
      event = "lost";
    else if (r.link != RemoteReader::Link::kUp && alive)
      event = "alive";
    if (st.deadline_missed > r.deadline_missed)
      rt.nodes[r.to_node].log->warn("deadline missed on {} ({} so far)", c.text,
                                    st.deadline_missed);
    r.deadline_missed = st.deadline_missed;
    if (st.samples_lost > r.samples_lost)
      rt.nodes[r.to_node].log->warn("{} samples lost on {}", st.samples_lost - r.samples_lost,
                                    c.text);
    r.samples_lost = st.samples_lost;
    r.lost_events = st.lost_events;
    if (event.empty()) continue;
    auto& n = rt.nodes[r.to_node];
    const bool first = r.link == RemoteReader::Link::kUnknown;
    r.link = event == "alive" ? RemoteReader::Link::kUp : RemoteReader::Link::kLost;
    if (event == "alive" && first)
      n.log->debug("link {} is up", c.text);
    else if (event == "alive")
      n.log->info("link {} is back (publisher alive again)", c.text);
    else
      n.log->warn("link {} lost: its publisher in process '{}' is not alive", c.text,
                  rt.g.processes[r.from_process]);
    int alive_remote = 0;
    for (auto& o : rt.readers)
      if (o.to_node == r.to_node && o.to_port == r.to_port && o.link != RemoteReader::Link::kLost)
        alive_remote++;
    n.input_connected[r.to_port] = (n.local_inputs[r.to_port] > 0 || alive_remote > 0) ? 1 : 0;
    if (rt.recording && !first) {
      std::string j = "{\"time_ns\": " + std::to_string(rt.clock_now()) + ", \"connection\": \"" +
                      c.text + "\", \"topic\": \"" + c.topic + "\", \"status\": \"" + event +
                      "\", \"matched\": " + std::to_string(st.matched) + "}";
      if (!rt.rec.write_message(rt.link_channel, rt.link_sequence++, uint64_t(rt.clock_now()),
                                uint64_t(rt.clock_now()),
                                reinterpret_cast<const uint8_t*>(j.data()), j.size()))
        rt.recording_failed();
    }
  }
}

std::shared_ptr<spdlog::logger> node_logger(const std::string& name) {
  if (auto l = spdlog::get(name)) return l;
  auto base = spdlog::default_logger();
  auto l = std::make_shared<spdlog::logger>(name, base->sinks().begin(), base->sinks().end());
  l->set_level(base->level());
  spdlog::register_logger(l);
  return l;
}

// ---- the parts of a run --------------------------------------------------------------------

ClockSettings effective_clock(const Graph& g, const RunOptions& opt) {
  ClockSettings clock = g.clock;
  if (opt.clock_mode) clock.mode = *opt.clock_mode;
  if (opt.duration_s >= 0) clock.duration_s = opt.duration_s;
  if (opt.realtime_factor >= 0) clock.realtime_factor = opt.realtime_factor;
  if (opt.seed >= 0) clock.seed = uint64_t(opt.seed);
  return clock;
}

// `--process NAME`: the index of the process this run plays. kExitOk or a refusal.
int select_process(const Graph& g, const RunOptions& opt, size_t& local_proc) {
  auto it = std::find(g.processes.begin(), g.processes.end(), opt.process);
  if (g.processes.empty()) {
    spdlog::error("{}: --process {} given but the graph declares no 'processes'", g.file,
                  opt.process);
    return kExitConfig;
  }
  if (it == g.processes.end()) {
    std::string all;
    for (auto& p : g.processes) all += (all.empty() ? "" : ", ") + p;
    spdlog::error("{}: unknown process '{}' (processes: {})", g.file, opt.process, all);
    return kExitConfig;
  }
  local_proc = size_t(it - g.processes.begin());
  bool any = std::any_of(g.nodes.begin(), g.nodes.end(),
                         [&](const ResolvedNode& n) { return n.process == local_proc; });
  if (!any) {
    spdlog::error("{}: process '{}' has no nodes in this graph (all disabled?): nothing to run",
                  g.file, opt.process);
    return kExitConfig;
  }
  return kExitOk;
}

// ---- recording: open the file, then declare its schemas, channels and metadata

int open_recording(Runtime& rt, const Graph& g, const std::string& record) {
  if (record.empty()) return kExitOk;
  if (!g.play_file.empty() && fs_same(record, g.play_file)) {
    spdlog::error("{}: the recording to write is the played recording {}: choose another --record",
                  g.play_loc.str(), g.play_file);
    return kExitConfig;
  }
  std::error_code ec;
  auto parent = std::filesystem::path(record).parent_path();
  if (!parent.empty() && !std::filesystem::create_directories(parent, ec) && ec) {
    // The folder's own errno (EROFS, EACCES, ...), not the ENOENT fopen would report.
    spdlog::error("cannot create the folder of the recording '{}': {}", record, ec.message());
    return kExitRuntime;
  }
  std::string err;
  if (!rt.rec.open(record, &err, {g.recording.compression, size_t(g.recording.chunk_kib) * 1024})) {
    spdlog::error("{}", err);
    return kExitRuntime;
  }
  rt.recording = true;
  return kExitOk;
}

void declare_recording(Runtime& rt, const RunOptions& opt, const ClockSettings& clock) {
  Graph& g = rt.g;
  std::map<std::string, uint16_t> schema_ids;
  for (const auto& s : all_schemas())
    schema_ids[s.name] = rt.rec.add_schema(s.name + "/" + std::to_string(s.version), "pelorus-c",
                                           describe_schema(s));
  std::vector<std::string> exclude = g.record_exclude;
  exclude.insert(exclude.end(), opt.record_exclude.begin(), opt.record_exclude.end());
  for (auto& n : rt.nodes) {
    if (!n.local) continue;
    const auto* d = n.spec->plugin->desc;
    for (uint32_t p = 0; p < d->output_count; ++p) {
      auto& out = n.outputs[p];
      if (!out.schema) continue;
      std::string topic = "/" + n.spec->name + "/" + d->outputs[p].name;
      bool skip = false;
      for (const auto& x : exclude) skip |= fnmatch(x.c_str(), topic.c_str(), 0) == 0;
      if (skip) {
        spdlog::debug("not recording {} (record_exclude)", topic);
        continue;
      }
      out.recorded = true;
      out.channel = rt.rec.add_channel(schema_ids[out.schema->name],
                                       "/" + n.spec->name + "/" + d->outputs[p].name, "pelorus-c",
                                       {{"node", n.spec->name}, {"plugin", n.spec->plugin_id}});
    }
  }
  std::map<std::string, std::string> meta{{"config", g.resolved_yaml},
                                          {"seed", std::to_string(clock.seed)},
                                          {"clock", clock_mode_name(clock.mode)},
                                          {"host_version", PELORUS_VERSION}};
  for (auto& n : rt.nodes)
    if (n.local)
      meta["plugin." + n.spec->name] = n.spec->plugin_id + " " + n.spec->plugin->desc->version;
  if (!opt.process.empty()) meta["process"] = opt.process;
  rt.rec.add_metadata("pelorus.run", meta);
  if (!rt.readers.empty()) {
    uint16_t ls =
        rt.rec.add_schema("pelorus.LinkStatus", "jsonschema",
                          R"({"type":"object","properties":{"time_ns":{"type":"integer"},)"
                          R"("connection":{"type":"string"},"topic":{"type":"string"},)"
                          R"("status":{"enum":["lost","alive"]},"matched":{"type":"integer"}}})");
    rt.link_channel = rt.rec.add_channel(ls, "/_pelorus/links", "json", {});
  }
}

// Foxglove views (record_views) and the live Foxglove WebSocket server (--foxglove-ws).
int start_views(Runtime& rt, const Graph& g, const RunOptions& opt) {
  if (!opt.foxglove_ws.empty()) {
    rt.ws = std::make_unique<FoxgloveServer>();
    std::string err;
    if (!rt.ws->start(opt.foxglove_ws, &err)) {
      spdlog::error("--foxglove-ws: {}", err);
      return kExitUsage;
    }
    spdlog::info("foxglove-ws: serving the views on port {}", rt.ws->port());
  }
  if ((rt.recording && g.recording.views) || rt.ws) {
    rt.views =
        std::make_unique<FoxgloveViews>(rt.recording && g.recording.views ? &rt.rec : nullptr,
                                        rt.ws.get(), view_options_from_config(g.resolved_yaml));
    rt.views->add_channels();
    std::vector<std::shared_ptr<spdlog::logger>> loggers{spdlog::default_logger()};
    for (auto& n : rt.nodes) loggers.push_back(n.log);
    rt.views->attach_log(loggers);
  }
  return kExitOk;
}

// ---- wiring: routes of every output, remote ends of crossing connections

// Returns true if a connection crosses processes.
bool wire(Runtime& rt, const std::function<bool(size_t)>& is_local, bool distributed) {
  Graph& g = rt.g;
  for (size_t i = 0; i < g.nodes.size(); ++i) {
    NodeRt& n = rt.nodes.emplace_back();
    n.spec = &g.nodes[i];
    n.rt = &rt;
    n.index = i;
    n.log = node_logger(n.spec->name);
    const auto* d = n.spec->plugin->desc;
    n.local = is_local(i);
    n.outputs.resize(d->output_count);
    n.input_connected.assign(d->input_count, 0);
    n.local_inputs.assign(d->input_count, 0);
    for (uint32_t p = 0; p < d->output_count; ++p)
      n.outputs[p].schema = find_schema(d->outputs[p].schema);
    if (n.spec->rate_hz > 0)
      n.period_ns = std::max<int64_t>(1, std::llround(1e9 / n.spec->rate_hz));
  }
  bool crosses = false;
  for (size_t ci = 0; ci < g.connections.size(); ++ci) {
    const auto& c = g.connections[ci];
    bool from_here = is_local(c.from_node), to_here = is_local(c.to_node);
    auto& r = rt.nodes[c.from_node].outputs[c.from_port];
    if (from_here && to_here) {
      (c.delay ? r.delayed : r.direct).push_back({c.to_node, uint32_t(c.to_port)});
      rt.nodes[c.to_node].local_inputs[c.to_port]++;
    } else if (from_here) {
      r.remote.push_back(rt.writers.size());
      rt.writers.push_back({ci, 0, 0});
    } else if (to_here) {
      RemoteReader rr;
      rr.conn = ci;
      rr.to_node = c.to_node;
      rr.to_port = uint32_t(c.to_port);
      rr.from_process = g.nodes[c.from_node].process;
      rr.schema = rt.nodes[c.from_node].outputs[c.from_port].schema;
      rt.readers.push_back(std::move(rr));
    }
    if (to_here) rt.nodes[c.to_node].input_connected[c.to_port] = 1;
    crosses |= distributed && g.nodes[c.from_node].process != g.nodes[c.to_node].process;
  }
  return crosses;
}

void warn_unrouted(const Runtime& rt) {
  for (const auto& n : rt.nodes) {
    if (!n.local) continue;
    for (uint32_t p = 0; p < n.spec->plugin->desc->output_count; ++p)
      if (!n.outputs[p].schema)
        spdlog::warn(
            "node '{}': output '{}' has schema '{}' unknown to this host; it is not routed",
            n.spec->name, n.spec->plugin->desc->outputs[p].name,
            n.spec->plugin->desc->outputs[p].schema);
  }
}

// ---- playback: every message of the played topics, in recorded order (open-loop replay)

// The play routes of each channel of `reader`; kExitOk or a refusal.
int play_routes(Runtime& rt, const McapReader& reader, const std::function<bool(size_t)>& is_local,
                std::map<uint16_t, std::vector<size_t>>& routes) {
  Graph& g = rt.g;
  for (size_t i = 0; i < g.play.size(); ++i) {
    const auto& r = g.play[i];
    if (!is_local(r.to_node)) continue;  // played by the process that runs the node
    const auto& in = rt.nodes[r.to_node].spec->plugin->desc->inputs[r.to_port];
    const std::string want = std::string(in.schema) + "/" + std::to_string(in.schema_version);
    bool found = false;
    for (const auto& [id, ch] : reader.channels()) {
      if (ch.topic != r.topic) continue;
      found = true;
      const std::string have = reader.schemas().count(ch.schema_id)
                                   ? reader.schemas().at(ch.schema_id).name
                                   : std::string("?");
      if (have != want) {
        spdlog::error("{}: play: topic {} in {} is {}, but {}.{} expects {}", r.loc.str(), r.topic,
                      g.play_file, have, rt.nodes[r.to_node].spec->name, in.name, want);
        return kExitConfig;
      }
      routes[id].push_back(i);
    }
    if (!found) {
      std::string topics;
      for (const auto& [id, ch] : reader.channels()) topics += " " + ch.topic;
      spdlog::error("{}: play: no topic {} in {} (it has:{})", r.loc.str(), r.topic, g.play_file,
                    topics);
      return kExitConfig;
    }
  }
  return kExitOk;
}

int load_playback(Runtime& rt, const std::function<bool(size_t)>& is_local) {
  Graph& g = rt.g;
  if (g.play_file.empty()) return kExitOk;
  McapReader reader;
  std::string err;
  if (!reader.open(g.play_file, &err)) {
    spdlog::error("{}: play: {}", g.play_loc.str(), err);
    return kExitRuntime;
  }
  // Channels are known only once the records have been read: one pass for them first.
  uint64_t first_log = UINT64_MAX;
  if (!reader.for_each([&](const McapMessage& m) { first_log = std::min(first_log, m.log_time); },
                       &err)) {
    spdlog::error("{}: play: {} is damaged: {}", g.play_loc.str(), g.play_file, err);
    return kExitRuntime;
  }
  std::map<uint16_t, std::vector<size_t>> routes;  // channel -> play routes
  // A wall-clock recording counts from the Unix epoch: play it from its first message.
  int64_t base = 0;
  if (auto md = reader.metadata().find("pelorus.run"); md != reader.metadata().end()) {
    auto ck = md->second.find("clock");
    if (ck != md->second.end() && ck->second == clock_mode_name(ClockMode::kWall) &&
        first_log != UINT64_MAX) {
      base = int64_t(first_log);
      spdlog::info("play: {} was recorded on the wall clock; played from its first message",
                   g.play_file);
    }
  }
  if (int rc = play_routes(rt, reader, is_local, routes)) return rc;
  size_t bad = 0;
  bool ok = reader.for_each(
      [&](const McapMessage& m) {
        auto it = routes.find(m.channel);
        if (it == routes.end()) return;
        for (size_t ri : it->second) {
          const auto& r = g.play[ri];
          const auto& in = rt.nodes[r.to_node].spec->plugin->desc->inputs[r.to_port];
          const Schema* schema = find_schema(in.schema);
          auto buf = std::make_shared<MessageBuffer>();
          std::string e;
          if (!schema || !deserialise(*schema, m.data, m.size, *buf, &e)) {
            if (bad++ < 5)
              spdlog::warn("play: {} message {} at {} ns skipped: {}", r.topic, m.sequence,
                           m.log_time, schema ? e : "schema unknown to this host");
            continue;
          }
          rt.played.push_back({int64_t(m.log_time) - base, ri, std::move(buf)});
        }
      },
      &err);
  if (!ok) {
    spdlog::error("{}: play: {} is damaged: {}", g.play_loc.str(), g.play_file, err);
    return kExitRuntime;
  }
  if (bad) spdlog::warn("play: {} malformed messages skipped", bad);
  std::stable_sort(rt.played.begin(), rt.played.end(),
                   [](const Played& a, const Played& b) { return a.time_ns < b.time_ns; });
  for (const auto& r : g.play)
    if (is_local(r.to_node)) rt.nodes[r.to_node].input_connected[r.to_port] = 1;
  spdlog::info("play: {} messages from {}", rt.played.size(), g.play_file);
  return kExitOk;
}

// ---- node instances: host tables, creation, configure, activate

void init_host(NodeRt& n) {
  n.host.struct_size = sizeof(pel_host_t);
  n.host.abi_version = PEL_ABI_VERSION_INIT;
  n.host.host_data = &n;
  n.host.node_name = n.spec->name.c_str();
  n.host.log = h_log;
  n.host.now_ns = h_now;
  n.host.publish = h_publish;
  n.host.get_param = h_get_param;
  n.host.seed = h_seed;
  n.host.request_stop = h_request_stop;
  n.host.input_connected = h_input_connected;
  n.host.get_extension = h_get_extension;
}

// Creates, configures and activates the local nodes (those created are added
// to `created`, for the shutdown). kExitOk or the exit code of the failure.
int start_nodes(Runtime& rt, std::vector<NodeRt*>& created) {
  for (auto& n : rt.nodes) {
    if (!n.local) continue;
    init_host(n);
    char err[512] = {0};
    const pel_plugin_factory_t* f = n.spec->plugin->library->factory;
    n.inst = f->create(f, n.spec->plugin_id.c_str(), &n.host, err, sizeof err);
    if (!n.inst) {
      spdlog::error("node '{}': cannot create {}: {}", n.spec->name, n.spec->plugin_id, err);
      return kExitRuntime;
    }
    created.push_back(&n);
  }
  for (NodeRt* n : created) {
    CallScope in(*n, "configure");
    if (n->inst->configure(n->inst) != PEL_OK) {
      spdlog::error("node '{}' ({}): {} failed: {}", n->spec->name, n->spec->plugin_id, "configure",
                    n->inst->last_error(n->inst));
      return kExitConfig;
    }
  }
  for (NodeRt* n : created) {
    CallScope in(*n, "activate");
    if (n->inst->activate(n->inst) != PEL_OK) {
      spdlog::error("node '{}' ({}): activate failed: {}", n->spec->name, n->spec->plugin_id,
                    n->inst->last_error(n->inst));
      return kExitRuntime;
    }
    n->active = true;
  }
  return kExitOk;
}

// Deactivates (reverse order), flushes what they published meanwhile, destroys.
void stop_nodes(Runtime& rt, const std::vector<NodeRt*>& created) {
  for (auto it = created.rbegin(); it != created.rend(); ++it) {
    NodeRt* n = *it;
    if (n->active) {
      n->active = false;
      CallScope in(*n, "deactivate");
      if (n->inst->deactivate(n->inst) != PEL_OK)
        spdlog::warn("node '{}': deactivate failed: {}", n->spec->name,
                     n->inst->last_error(n->inst));
    }
  }
  rt.drain();  // messages published during deactivate go to the recording only
  for (auto it = created.rbegin(); it != created.rend(); ++it) (*it)->inst->destroy((*it)->inst);
}

// ---- the transport of a distributed run: its instance and one endpoint per crossing connection

struct Transport {
  NodeRt node;
  bool active = false;
  uint32_t clock_writer = 0, clock_reader = 0;  // the lockstep's control topic
};

// Brings the transport up. kExitOk or the exit code of the failure.
int start_transport(Runtime& rt, Transport& t, bool lockstep) {
  Graph& g = rt.g;
  int result = kExitOk;
  auto fail_transport = [&](const std::string& what, int code = kExitRuntime) {
    spdlog::error("transport ({}): {}", g.transport ? g.transport->plugin_id : "-", what);
    result = code;
  };
  NodeRt& tnode = t.node;
  tnode.spec = &*g.transport;
  tnode.rt = &rt;
  tnode.index = SIZE_MAX;
  tnode.log = node_logger("transport");
  init_host(tnode);
  char err[512] = {0};
  const pel_plugin_factory_t* f = tnode.spec->plugin->library->factory;
  tnode.inst = f->create(f, tnode.spec->plugin_id.c_str(), &tnode.host, err, sizeof err);
  if (!tnode.inst) {
    fail_transport(std::string("cannot create: ") + err);
  } else if (tnode.inst->configure(tnode.inst) != PEL_OK) {
    fail_transport(std::string("configure failed: ") + tnode.inst->last_error(tnode.inst),
                   kExitConfig);
  } else if (tnode.inst->activate(tnode.inst) != PEL_OK) {
    fail_transport(std::string("activate failed: ") + tnode.inst->last_error(tnode.inst));
  } else {
    t.active = true;
    rt.tp = tnode.inst->get_extension
                ? static_cast<const pel_transport_t*>(
                      tnode.inst->get_extension(tnode.inst, PEL_EXT_TRANSPORT))
                : nullptr;
    if (!rt.tp || rt.tp->struct_size < sizeof(pel_transport_t))
      fail_transport("the plugin does not provide " PEL_EXT_TRANSPORT);
  }
  // One endpoint per crossing connection, typed by its schema.
  auto open = [&](auto open_fn, const char* what, size_t conn, const Schema* sc, uint32_t* id) {
    const auto& c = g.connections[conn];
    const std::string type = sc ? sc->name + "/" + std::to_string(sc->version) : "";
    pel_qos_t q = qos_of(c.qos);
    // The lockstep waits for every sample it was told about: a keep-last
    // history could drop one before it is acknowledged, so keep all.
    if (lockstep && c.qos.reliable) q.history_depth = 0;
    if (sc && open_fn(rt.tp, c.topic.c_str(), type.c_str(), &q, id) == PEL_OK) return true;
    fail_transport(std::string("cannot open a ") + what + " for " + c.text + " on topic " +
                   c.topic + ": " +
                   (sc ? rt.tp->last_error(rt.tp) : "schema unknown to this host"));
    return false;
  };
  for (auto& w : rt.writers) {
    const auto& c = g.connections[w.conn];
    if (result != kExitOk || !open(rt.tp->open_writer, "writer", w.conn,
                                   rt.nodes[c.from_node].outputs[c.from_port].schema, &w.id))
      break;
  }
  for (auto& r : rt.readers)
    if (result != kExitOk || !open(rt.tp->open_reader, "reader", r.conn, r.schema, &r.id)) break;
  if (result == kExitOk && lockstep) {
    std::string topic = "pelorus/" + g.topic_name + "/_clock";
    ConnectionQos cq;  // reliable, keep all
    pel_qos_t q = qos_of(cq);
    if (rt.tp->open_writer(rt.tp, topic.c_str(), "pelorus.Clock/1", &q, &t.clock_writer) !=
            PEL_OK ||
        rt.tp->open_reader(rt.tp, topic.c_str(), "pelorus.Clock/1", &q, &t.clock_reader) != PEL_OK)
      fail_transport("cannot open the clock topic " + topic + ": " + rt.tp->last_error(rt.tp));
  }
  return result;
}

void stop_transport(Runtime& rt, Transport& t) {
  if (!t.node.inst) return;
  for (auto& r : rt.readers)
    if (r.malformed)
      spdlog::warn("{}: {} malformed samples dropped", rt.g.connections[r.conn].text, r.malformed);
  rt.tp = nullptr;
  if (t.active && t.node.inst->deactivate(t.node.inst) != PEL_OK)
    spdlog::warn("transport: deactivate failed: {}", t.node.inst->last_error(t.node.inst));
  t.node.inst->destroy(t.node.inst);
}

// What the parts of a distributed run must agree on: the graph, its effective
// clock, and how the crossing connections are carried (not the transport's
// own parameters).
uint64_t graph_hash(const Graph& g, const ClockSettings& clock) {
  std::string id = g.resolved_yaml + "\nclock " + clock_mode_name(clock.mode) + " " +
                   std::to_string(clock.seed) + " " + std::to_string(clock.duration_s) + " " +
                   std::to_string(clock.realtime_factor) + "\nplay " + g.play_file;
  for (const auto& c : g.connections)
    id += "\n" + c.text + " " + c.topic + " " + std::to_string(c.qos.reliable) + " " +
          std::to_string(c.qos.history_depth) + " " + std::to_string(c.qos.deadline_s) + " " +
          std::to_string(c.qos.liveliness_s);
  for (const auto& n : g.nodes)
    id += "\n" + n.name + " " + n.plugin_id + " " + n.plugin->desc->version + " " +
          on_error_name(n.on_error);
  return fnv1a(id);
}

// ---- the shared clock of a distributed run on simulated time (see "control messages")

class Lockstep {
 public:
  Lockstep(Runtime& rt, const RunOptions& opt, size_t local_proc, std::vector<size_t> peers,
           uint64_t graph_hash, const Transport& t)
      : rt_(rt),
        g_(rt.g),
        opt_(opt),
        local_proc_(local_proc),
        peers_(std::move(peers)),
        graph_hash_(graph_hash),
        clock_writer_(t.clock_writer),
        clock_reader_(t.clock_reader),
        deliver_limit_(rt.readers.size(), 0),
        peer_timeout_ns_(ns_of(std::max(0.1, opt.peer_timeout_s))) {
    for (size_t p : peers_) peer_mask_ |= 1ull << p;
  }

  uint64_t deliver_limit(size_t reader) const { return deliver_limit_[reader]; }

  // Start-up: every peer is there, runs the same graph, and every connection is matched.
  bool handshake() {
    uint64_t all = 1ull << local_proc_;
    for (size_t p : peers_) all |= 1ull << p;
    uint64_t seen = 1ull << local_proc_, confirmed = 0;
    auto send_hello = [&] {
      ClockMsg h;
      h.kind = kHello;
      h.process = uint32_t(local_proc_);
      h.graph_hash = graph_hash_;
      h.seen_mask = seen;
      send(h);
    };
    auto start = std::chrono::steady_clock::now();
    auto last_hello = start - std::chrono::seconds(1);
    spdlog::info("process '{}': waiting for {}", opt_.process, peer_names(peers_));
    for (;;) {
      auto nowc = std::chrono::steady_clock::now();
      if (nowc - last_hello > std::chrono::milliseconds(100)) {
        send_hello();
        last_hello = nowc;
      }
      poll();
      if (duplicate_) return false;
      if (!take_hellos(seen, confirmed, all)) return false;
      if (((confirmed | (1ull << local_proc_)) & all) == all && (seen & all) == all &&
          endpoints_matched()) {
        send_hello();  // a last one, so that every peer sees our complete set
        spdlog::info("process '{}': all processes connected", opt_.process);
        handshake_done_ = true;
        return true;
      }
      if (g_stop_requested.load()) return false;
      if (nowc - start > std::chrono::nanoseconds(peer_timeout_ns_)) {
        std::vector<size_t> missing;
        for (size_t p : peers_)
          if (!((seen >> p) & 1) || !((confirmed >> p) & 1)) missing.push_back(p);
        spdlog::error("process '{}': no complete connection to {} after {:.0f} s", opt_.process,
                      missing.empty() ? std::string("the peers' endpoints") : peer_names(missing),
                      std::chrono::duration<double>(nowc - start).count());
        return false;
      }
      rt_.tp->wait(rt_.tp, 20'000'000);
    }
  }

  // End of tick k: tell the peers, then wait for theirs and for every sample
  // they counted. Returns false if a peer cannot be heard (failure set).
  bool barrier(int64_t& next, bool& stop, std::string& reason, int& peer_exit) {
    send_done(next, stop);
    std::map<size_t, ClockMsg> got;
    auto last_progress = std::chrono::steady_clock::now();
    for (;;) {
      poll();
      size_t before = got.size();
      collect_done(got);
      if (peers_done(got)) break;
      auto nowc = std::chrono::steady_clock::now();
      if (got.size() != before) last_progress = nowc;
      if (g_stop_requested.load()) {
        rt_.stop_reason = "interrupted";
        rt_.cause = StopCause::kInterrupted;
        return false;
      }
      if (nowc - last_progress > std::chrono::nanoseconds(peer_timeout_ns_)) {
        std::vector<size_t> missing;
        for (size_t p : peers_)
          if (!got.count(p)) missing.push_back(p);
        rt_.stop_reason =
            "no answer from process " +
            (missing.empty() ? std::string("(samples missing)") : peer_names(missing)) + " for " +
            std::to_string(opt_.peer_timeout_s) +
            " s at t = " + std::to_string(double(rt_.now) * 1e-9) + " s";
        rt_.cause = StopCause::kPeer;
        rt_.failure = kExitRuntime;
        return false;
      }
      rt_.tp->wait(rt_.tp, 20'000'000);
    }
    for (auto& [p, m] : got) {
      if (m.kind == kDone) next = std::min(next, m.next);
      if (m.kind == kBye || m.stop) {
        stop = true;
        if (reason.empty())
          reason = "process '" + g_.processes[p] + "' " + (m.kind == kBye ? "ended" : "stopped") +
                   (m.reason.empty() ? "" : ": " + m.reason);
        if (m.exit_code != 0) peer_exit = kExitRuntime;
      }
    }
    tick_k_++;
    return true;
  }

  // Peers still in the lockstep learn that we left instead of timing out;
  // after a normal end, waiting for their BYE (briefly) makes sure they read
  // our last DONE before this process takes its endpoints down.
  void bye(int result) {
    ClockMsg bye;
    bye.kind = kBye;
    bye.process = uint32_t(local_proc_);
    bye.graph_hash = graph_hash_;
    bye.exit_code = uint32_t(result);
    bye.reason = !rt_.stop_reason.empty()
                     ? rt_.stop_reason
                     : (result == kExitConfig ? std::string("its nodes failed to configure")
                                              : "exit code " + std::to_string(result));
    send(bye);
    std::set<uint32_t> byes;
    for (auto& m : inbox_)
      if (m.kind == kBye) byes.insert(m.process);
    auto until = std::chrono::steady_clock::now() + std::chrono::seconds(handshake_done_ ? 2 : 0);
    while (byes.size() < peers_.size() && std::chrono::steady_clock::now() < until &&
           !g_stop_requested.load()) {
      rt_.tp->wait(rt_.tp, 10'000'000);
      poll();
      for (auto& m : inbox_)
        if (m.kind == kBye) byes.insert(m.process);
      inbox_.clear();
    }
  }

 private:
  Runtime& rt_;
  Graph& g_;
  const RunOptions& opt_;
  size_t local_proc_;
  std::vector<size_t> peers_;
  uint64_t graph_hash_;
  uint32_t clock_writer_, clock_reader_;
  std::deque<ClockMsg> inbox_;
  uint64_t peer_mask_ = 0;
  const uint64_t instance_id_ =
      std::random_device{}() ^ (uint64_t(std::random_device{}()) << 32) ^ uint64_t(getpid());
  bool duplicate_ = false;
  bool handshake_done_ = false;
  std::vector<uint64_t> deliver_limit_;
  uint64_t tick_k_ = 0;
  int64_t peer_timeout_ns_;

  std::string peer_names(const std::vector<size_t>& ps) const {
    std::string s;
    for (size_t p : ps) s += (s.empty() ? "" : ", ") + g_.processes[p];
    return s;
  }

  void send(const ClockMsg& m) {
    ClockMsg c = m;
    c.instance = instance_id_;
    auto b = encode(c);
    if (rt_.tp->write(rt_.tp, clock_writer_, b.data(), b.size()) != PEL_OK)
      spdlog::warn("transport: clock message not sent: {}", rt_.tp->last_error(rt_.tp));
  }

  void poll() {
    uint32_t count = 0;
    rt_.tp->take(
        rt_.tp, clock_reader_,
        [](void* user, const void* data, size_t size) {
          ClockMsg m;
          if (decode(static_cast<const uint8_t*>(data), size, m))
            static_cast<std::deque<ClockMsg>*>(user)->push_back(std::move(m));
        },
        &inbox_, &count);
    // Our own messages may come back (same topic); another run of our process
    // on the same domain is an error; anything from a process that takes no
    // part in this run is foreign and ignored.
    for (auto it = inbox_.begin(); it != inbox_.end();) {
      if (it->process == local_proc_ && it->instance != instance_id_ && !duplicate_) {
        duplicate_ = true;
        spdlog::error("another run of process '{}' is on this transport (same DDS domain?)",
                      opt_.process);
      }
      bool peer = it->process < 64 && ((peer_mask_ >> it->process) & 1);
      it = peer ? std::next(it) : inbox_.erase(it);
    }
  }

  // HELLOs received during the handshake; false (error logged) on a BYE or another graph.
  bool take_hellos(uint64_t& seen, uint64_t& confirmed, uint64_t all) {
    for (auto it = inbox_.begin(); it != inbox_.end();) {
      if (it->kind == kBye) {
        spdlog::error("process '{}' ended before the run started{}", g_.processes[it->process],
                      it->reason.empty() ? "" : ": " + it->reason);
        return false;
      }
      if (it->kind != kHello) {
        ++it;
        continue;
      }
      if (it->graph_hash != graph_hash_) {
        spdlog::error(
            "process '{}' runs a different graph than this one ({}): check that both "
            "use the same config and --set options",
            it->process < g_.processes.size() ? g_.processes[it->process] : "?", g_.file);
        return false;
      }
      seen |= 1ull << it->process;
      if ((it->seen_mask & all) == all) confirmed |= 1ull << it->process;
      it = inbox_.erase(it);
    }
    return true;
  }

  bool endpoints_matched() const {
    auto has_peer = [&](auto status_fn, uint32_t id) {
      pel_endpoint_status_t st{};
      st.struct_size = sizeof st;
      return status_fn(rt_.tp, id, &st) == PEL_OK && st.matched > 0;
    };
    bool matched = true;
    for (auto& w : rt_.writers) matched &= has_peer(rt_.tp->writer_status, w.id);
    for (auto& r : rt_.readers) matched &= has_peer(rt_.tp->reader_status, r.id);
    return matched;
  }

  void send_done(int64_t next, bool stop) {
    ClockMsg d;
    d.kind = kDone;
    d.process = uint32_t(local_proc_);
    d.graph_hash = graph_hash_;
    d.tick = tick_k_;
    d.next = next;
    d.stop = stop ? 1 : 0;
    d.exit_code = uint32_t(rt_.failure);
    d.reason = stop ? rt_.stop_reason : "";
    for (auto& w : rt_.writers) d.counts.push_back({uint32_t(w.conn), w.written});
    send(d);
  }

  // Moves this tick's DONEs (and any BYE) from the inbox into `got`.
  void collect_done(std::map<size_t, ClockMsg>& got) {
    for (auto it = inbox_.begin(); it != inbox_.end();) {
      if (it->kind == kHello) {
        it = inbox_.erase(it);
      } else if (it->kind == kDone && it->tick == tick_k_) {
        got[it->process] = *it;
        it = inbox_.erase(it);
      } else if (it->kind == kBye) {
        // A BYE right behind this tick's DONE adds nothing; keep it for the
        // end-of-run wait instead.
        if (!got.count(it->process)) got[it->process] = *it;
        ++it;
      } else if (it->kind == kDone && it->tick < tick_k_) {
        it = inbox_.erase(it);  // stale (cannot happen with an in-order transport)
      } else {
        ++it;  // a later tick of a faster peer
      }
    }
  }

  // True when the tick can end: a peer left, or every peer is done and every
  // sample it counted on a reliable connection has arrived.
  bool peers_done(const std::map<size_t, ClockMsg>& got) {
    for (auto& [p, m] : got)
      if (m.kind == kBye) return true;
    if (got.size() != peers_.size()) return false;
    take_all(rt_);
    bool all = true;
    for (size_t i = 0; i < rt_.readers.size(); ++i) {
      auto& r = rt_.readers[i];
      uint64_t need = 0;
      for (auto [c, n] : got.at(r.from_process).counts)
        if (c == r.conn) need = n;
      deliver_limit_[i] = need;
      if (r.taken < need && g_.connections[r.conn].qos.reliable) all = false;
    }
    return all;
  }
};

// ---- the scheduler loop

class Scheduler {
 public:
  Scheduler(Runtime& rt, const ClockSettings& clock, Lockstep* lockstep, bool distributed)
      : rt_(rt),
        clock_(clock),
        lockstep_(lockstep),
        distributed_(distributed),
        duration_ns_(clock.duration_s > 0 ? std::llround(clock.duration_s * 1e9) : -1) {}

  // Runs until a stop; the exit code of the run (kExitOk if nothing failed).
  int run() {
    int result = kExitOk;
    for (;;) {
      if (g_stop_requested.load() && !rt_.stop) {
        rt_.stop = true;
        rt_.stop_reason = "interrupted";
        rt_.cause = StopCause::kInterrupted;
        result = kExitInterrupted;
      }
      if (rt_.stop && !lockstep_) break;
      int64_t next = next_due();
      if (rt_.stop && !lockstep_) break;  // the end of the played recording
      if (lockstep_) {
        bool ended = false;
        if (!agree(next, ended)) {
          if (rt_.cause == StopCause::kInterrupted) result = kExitInterrupted;
          break;
        }
        if (ended) break;
      } else if (distributed_ && !rt_.readers.empty()) {
        // Wall clock: keep polling the links even when nothing local is due.
        next = std::min(next, rt_.now + 10'000'000);
      }
      if (next == INT64_MAX) {
        rt_.stop_reason = "no periodic node left to run";
        rt_.cause = StopCause::kNoPeriodicNode;
        break;
      }
      if (duration_ns_ >= 0 && next > duration_ns_) {
        rt_.stop_reason = "duration reached";
        rt_.cause = StopCause::kDuration;
        break;
      }
      pace(next);
      tick(next);
    }
    if (rt_.failure) result = rt_.failure;
    spdlog::info("run ended at t = {:.3f} s: {}", double(rt_.now) * 1e-9, rt_.stop_reason);
    return result;
  }

  uint64_t ticks() const { return ticks_; }
  std::chrono::steady_clock::time_point start() const { return t0_; }

 private:
  Runtime& rt_;
  const ClockSettings& clock_;
  Lockstep* lockstep_;
  bool distributed_;
  int64_t duration_ns_;
  std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
  uint64_t ticks_ = 0;

  // The next time anything is due; at the end of a played recording (and no
  // duration) the run stops.
  int64_t next_due() {
    int64_t next = INT64_MAX;
    for (auto& n : rt_.nodes)
      if (n.active && n.period_ns > 0) next = std::min(next, n.next_due);
    if (!rt_.delayed.empty()) next = std::min(next, rt_.now + 1);
    if (rt_.play_next < rt_.played.size()) {
      next = std::min(next, std::max(rt_.now, rt_.played[rt_.play_next].time_ns));
    } else if (!rt_.played.empty() && duration_ns_ < 0 && !rt_.stop) {
      rt_.stop = true;
      rt_.stop_reason = "end of the played recording";
      rt_.cause = StopCause::kEndOfPlayback;
      // in lockstep the barrier ends every part at this tick
    }
    return next;
  }

  // Lockstep: what we wrote this tick reaches the peers at the next tick, like
  // a delayed connection; then every process agrees on time and stop. False
  // if a peer cannot be heard; `ended` when the run stops at this tick.
  bool agree(int64_t& next, bool& ended) {
    if (rt_.wrote_remote) next = std::min(next, rt_.now + 1);
    rt_.wrote_remote = false;
    bool stop = rt_.stop;
    std::string reason;
    int peer_exit = 0;
    if (!lockstep_->barrier(next, stop, reason, peer_exit)) return false;
    if (stop) {
      if (!rt_.stop) {
        rt_.stop = true;
        rt_.stop_reason = reason;
        rt_.cause = StopCause::kPeer;
        if (peer_exit && !rt_.failure) rt_.failure = peer_exit;
      }
      ended = true;
    }
    return true;
  }

  void pace(int64_t next) {
    if (!rt_.wall && clock_.realtime_factor <= 0) return;
    double f = rt_.wall ? 1.0 : clock_.realtime_factor;
    auto target = t0_ + std::chrono::nanoseconds(int64_t(double(next) / f));
    // Sleep in slices so that SIGINT is honoured promptly.
    while (std::chrono::steady_clock::now() < target && !g_stop_requested.load())
      std::this_thread::sleep_until(
          std::min(target, std::chrono::steady_clock::now() + std::chrono::milliseconds(50)));
  }

  void tick(int64_t next) {
    rt_.now = next;
    ticks_++;
    // In lockstep a peer's loss shows as a missing DONE (or its BYE), never
    // as a wall-clock lease event that would make the run timing-dependent.
    if (rt_.tp && !lockstep_) {
      take_all(rt_);
      update_links(rt_);
    }
    if (!rt_.delayed.empty() || !rt_.readers.empty()) {
      for (auto& d : rt_.delayed) rt_.queue.push_back(std::move(d));
      rt_.delayed.clear();
      for (size_t i = 0; i < rt_.readers.size(); ++i)
        deliver_pending(rt_, rt_.readers[i], lockstep_ ? lockstep_->deliver_limit(i) : UINT64_MAX);
      rt_.drain();
    }
    // Played messages of this instant, as they were delivered in the recorded run:
    // before the periodic steps that followed their publication.
    while (rt_.play_next < rt_.played.size() && rt_.played[rt_.play_next].time_ns <= rt_.now) {
      const Played& p = rt_.played[rt_.play_next++];
      rt_.queue.push_back({rt_.g.play[p.route].to_node, rt_.g.play[p.route].to_port, p.msg});
    }
    rt_.drain();
    for (auto& n : rt_.nodes) {
      if (rt_.failure) break;
      if (!n.active || n.period_ns <= 0 || n.next_due != rt_.now) continue;
      n.ticks++;
      n.periodic_steps++;
      pel_status_t st;
      {
        CallScope in(n, "step");
        st = n.inst->step(n.inst, rt_.clock_now());
      }
      rt_.handle(n, st, "step");
      // Integer schedule: phase 0 plus k periods, so that rates never drift.
      n.next_due = int64_t(n.periodic_steps * uint64_t(n.period_ns));
      rt_.drain();
    }
  }
};

// Processes that share this run: the lockstep waits for all of them.
std::vector<size_t> peers_of(const Graph& g, size_t local_proc) {
  std::vector<size_t> peers;
  for (size_t p = 0; p < g.processes.size(); ++p) {
    if (p == local_proc) continue;
    bool used = false;
    for (const auto& nd : g.nodes) used |= nd.process == p;
    if (used) peers.push_back(p);
  }
  return peers;
}

}  // namespace

int run_graph(Graph& g, const RunOptions& opt) {
  g_running.store(true);  // a first SIGINT from now on ends the run cleanly
  Runtime rt(g);
  const ClockSettings clock = effective_clock(g, opt);
  rt.wall = clock.mode == ClockMode::kWall;
  rt.seed = clock.seed;
  size_t local_proc = 0;
  const bool distributed = !opt.process.empty();
  if (distributed)
    if (int rc = select_process(g, opt, local_proc)) return rc;
  std::function<bool(size_t)> is_local = [&](size_t node) {
    return !distributed || g.nodes[node].process == local_proc;
  };
  rt.wall_epoch = std::chrono::duration_cast<std::chrono::nanoseconds>(
                      std::chrono::system_clock::now().time_since_epoch())
                      .count();
  const std::string record =
      opt.no_record ? ""
                    : (!opt.record_path.empty() ? opt.record_path : g.record_path.value_or(""));
  if (int rc = open_recording(rt, g, record)) return rc;
  const bool crosses = wire(rt, is_local, distributed);
  if (int rc = load_playback(rt, is_local)) return rc;
  const std::vector<size_t> peers = distributed ? peers_of(g, local_proc) : std::vector<size_t>{};
  if (distributed && (crosses || !peers.empty()) && !g.transport) {
    spdlog::error("{}: the graph places nodes in several processes but has no 'transport'", g.file);
    return kExitConfig;
  }
  if (rt.recording) declare_recording(rt, opt, clock);
  if (int rc = start_views(rt, g, opt)) return rc;
  if (rt.recording && rt.rec.failed()) {
    spdlog::error("recording: {}", rt.rec.error());
    rt.rec.close();
    return kExitRuntime;
  }
  warn_unrouted(rt);

  // The transport comes up before every node (so that nothing a node publishes
  // in activate() is lost) and goes down after all of them.
  int result = kExitOk;
  Transport transport;
  const bool lockstep = distributed && !rt.wall && !peers.empty();
  rt.lockstep = lockstep;
  if (distributed && g.transport && (crosses || !peers.empty()))
    result = start_transport(rt, transport, lockstep);
  std::optional<Lockstep> step;
  if (lockstep) step.emplace(rt, opt, local_proc, peers, graph_hash(g, clock), transport);
  if (result == kExitOk && lockstep && !step->handshake())
    result = g_stop_requested.load() ? kExitInterrupted : kExitRuntime;

  std::vector<NodeRt*> created;
  if (result == kExitOk) result = start_nodes(rt, created);
  Scheduler scheduler(rt, clock, step ? &*step : nullptr, distributed);
  if (result == kExitOk) result = scheduler.run();

  // ---- shutdown: deactivate, destroy (reverse order), then flush the recording
  stop_nodes(rt, created);
  if (transport.node.inst && lockstep && rt.tp) step->bye(result);
  stop_transport(rt, transport);
  if (rt.views) rt.views->finish();
  if (rt.ws) spdlog::info("foxglove-ws: {}", rt.ws->summary());
  if (rt.recording && !rt.rec.close()) {
    spdlog::error("recording: {}", rt.rec.error());
    if (result == kExitOk || result == kExitInterrupted) result = kExitRuntime;
  }
  double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - scheduler.start()).count();
  spdlog::debug("{} ticks, {} messages delivered, {:.3f} s wall", scheduler.ticks(), rt.delivered,
                wall_s);
  if (!record.empty() && result != kExitConfig && !rt.rec.failed()) {
    const auto& st = rt.rec.stats();
    spdlog::info("recorded {} messages, {} channels, {} schemas, {} chunks ({})", st.messages,
                 st.channels, st.schemas, st.chunks,
                 g.recording.compression == McapCompression::None
                     ? "uncompressed"
                     : mcap_compression_name(g.recording.compression));
    spdlog::info("recording: {}", record);
  }
  return result;
}

}  // namespace pelorus::host
