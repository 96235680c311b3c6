#include "runtime.hpp"

#include <fnmatch.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <deque>
#include <filesystem>
#include <thread>

#include "mcap.hpp"
#include "schema.hpp"

namespace pelorus::host {

std::atomic<bool> g_stop_requested{false};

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
  bool active = false;
  int64_t period_ns = 0;
  int64_t next_due = 0;
  uint64_t ticks = 0;
  uint64_t periodic_steps = 0;
  uint64_t published = 0, received = 0, errors = 0;
};

struct Runtime {
  Graph& g;
  std::deque<NodeRt> nodes;
  std::deque<Delivery> queue;
  std::vector<Delivery> delayed;
  McapWriter rec;
  bool recording = false;
  bool wall = false;
  int64_t now = 0;         // scheduler time, ns since start
  int64_t wall_epoch = 0;  // wall clock at start, ns since the Unix epoch
  uint64_t seed = 1;
  bool stop = false;
  std::string stop_reason;
  int failure = 0;  // exit code if a node failed
  uint64_t delivered = 0;
  explicit Runtime(Graph& gr) : g(gr) {}

  int64_t clock_now() const { return wall ? wall_epoch + now : now; }

  // Applies a node's error policy after a failed call. Returns false if the node is now inactive.
  bool handle(NodeRt& n, pel_status_t st, const char* what) {
    if (st == PEL_OK) return true;
    n.errors++;
    std::string reason = n.inst->last_error ? n.inst->last_error(n.inst) : "";
    n.log->error("{} failed (status {}): {}", what, int(st), reason);
    const std::string& pol = n.spec->on_error;
    if (pol == "stop") {
      stop = true;
      failure = kExitRuntime;
      stop_reason = "node '" + n.spec->name + "' " + what + " failed: " + reason;
      return false;
    }
    // A fatal status ends the node even under `continue`: it said it is unusable.
    if (st == PEL_ERR_FATAL || pol == "deactivate") {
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
        return;
      }
      NodeRt& n = nodes[d.node];
      if (!n.active) continue;
      n.received++;
      delivered++;
      if (!handle(n, n.inst->on_input(n.inst, d.port, d.msg->view()), "on_input")) continue;
      if (int(d.port) == n.spec->trigger_port) {
        n.ticks++;
        handle(n, n.inst->step(n.inst, clock_now()), "step");
      }
    }
  }
};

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
  }
}
int h_input_connected(const pel_host_t* h, uint32_t port) {
  auto& n = self(h);
  return port < n.input_connected.size() ? n.input_connected[port] : 0;
}
pel_status_t h_get_param(const pel_host_t* h, const char* name, pel_param_value_t* out) {
  auto& n = self(h);
  if (!name || !out) return PEL_ERR_INVALID_ARGUMENT;
  const auto* d = n.spec->plugin->desc;
  for (uint32_t i = 0; i < d->param_count; ++i)
    if (std::strcmp(d->params[i].name, name) == 0) {
      *out = n.spec->params[i];
      return PEL_OK;
    }
  return PEL_ERR_NOT_FOUND;
}
pel_status_t h_publish(const pel_host_t* h, uint32_t port, const void* msg) {
  auto& n = self(h);
  Runtime& rt = *n.rt;
  if (port >= n.outputs.size()) {
    n.log->error("publish on output index {} but the plugin declares {} outputs", port,
                 n.outputs.size());
    return PEL_ERR_INVALID_ARGUMENT;
  }
  OutputRoute& out = n.outputs[port];
  if (!out.schema) return PEL_ERR_UNSUPPORTED;
  std::string err = validate_message(*out.schema, msg);
  if (!err.empty()) {
    n.log->error("malformed message on output '{}' ({}): {}",
                 n.spec->plugin->desc->outputs[port].name, out.schema->name, err);
    return PEL_ERR_INVALID_ARGUMENT;
  }
  n.published++;
  if (!out.recorded && out.direct.empty() && out.delayed.empty()) return PEL_OK;
  auto buf = std::make_shared<MessageBuffer>();
  // One copy per publish: recorded as is, then its spans are pointed into it
  // for every subscriber.
  serialise_into(*out.schema, msg, *buf);
  if (out.recorded) {
    pel_header_t hd;
    std::memcpy(&hd, msg, sizeof hd);
    rt.rec.write_message(out.channel, out.sequence++, uint64_t(rt.clock_now()),
                         uint64_t(hd.stamp_ns), buf->bytes(), buf->size);
  }
  patch_spans(*out.schema, *buf, nullptr);  // cannot fail: the host laid the buffer out
  std::shared_ptr<const MessageBuffer> cbuf = buf;
  for (auto [node, p] : out.direct) rt.queue.push_back({node, p, cbuf});
  for (auto [node, p] : out.delayed) rt.delayed.push_back({node, p, cbuf});
  return PEL_OK;
}

std::shared_ptr<spdlog::logger> node_logger(const std::string& name) {
  if (auto l = spdlog::get(name)) return l;
  auto base = spdlog::default_logger();
  auto l = std::make_shared<spdlog::logger>(name, base->sinks().begin(), base->sinks().end());
  l->set_level(base->level());
  spdlog::register_logger(l);
  return l;
}

}  // namespace

int run_graph(Graph& g, const RunOptions& opt) {
  Runtime rt(g);
  ClockSettings clock = g.clock;
  if (!opt.clock_mode.empty()) clock.mode = opt.clock_mode;
  if (opt.duration_s >= 0) clock.duration_s = opt.duration_s;
  if (opt.realtime_factor >= 0) clock.realtime_factor = opt.realtime_factor;
  if (opt.seed >= 0) clock.seed = uint64_t(opt.seed);
  rt.wall = clock.mode == "wall";
  rt.seed = clock.seed;
  rt.wall_epoch = std::chrono::duration_cast<std::chrono::nanoseconds>(
                      std::chrono::system_clock::now().time_since_epoch())
                      .count();

  std::string record =
      opt.no_record ? ""
                    : (!opt.record_path.empty() ? opt.record_path : g.record_path.value_or(""));
  if (!record.empty()) {
    std::error_code ec;
    auto parent = std::filesystem::path(record).parent_path();
    if (!parent.empty()) std::filesystem::create_directories(parent, ec);
    std::string err;
    if (!rt.rec.open(record, &err)) {
      spdlog::error("{}", err);
      return kExitRuntime;
    }
    rt.recording = true;
  }

  // ---- wiring
  for (size_t i = 0; i < g.nodes.size(); ++i) {
    NodeRt& n = rt.nodes.emplace_back();
    n.spec = &g.nodes[i];
    n.rt = &rt;
    n.index = i;
    n.log = node_logger(n.spec->name);
    const auto* d = n.spec->plugin->desc;
    n.outputs.resize(d->output_count);
    n.input_connected.assign(d->input_count, 0);
    for (uint32_t p = 0; p < d->output_count; ++p)
      n.outputs[p].schema = find_schema(d->outputs[p].schema);
    if (n.spec->rate_hz > 0)
      n.period_ns = std::max<int64_t>(1, std::llround(1e9 / n.spec->rate_hz));
  }
  for (const auto& c : g.connections) {
    auto& r = rt.nodes[c.from_node].outputs[c.from_port];
    (c.delay ? r.delayed : r.direct).push_back({c.to_node, uint32_t(c.to_port)});
    rt.nodes[c.to_node].input_connected[c.to_port] = 1;
  }
  if (rt.recording) {
    std::map<std::string, uint16_t> schema_ids;
    for (const auto& s : all_schemas())
      schema_ids[s.name] = rt.rec.add_schema(s.name + "/" + std::to_string(s.version), "pelorus-c",
                                             describe_schema(s));
    std::vector<std::string> exclude = g.record_exclude;
    exclude.insert(exclude.end(), opt.record_exclude.begin(), opt.record_exclude.end());
    for (auto& n : rt.nodes) {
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
                                            {"clock", clock.mode},
                                            {"host_version", PELORUS_VERSION}};
    for (auto& n : rt.nodes)
      meta["plugin." + n.spec->name] = n.spec->plugin_id + " " + n.spec->plugin->desc->version;
    rt.rec.add_metadata("pelorus.run", meta);
  }
  for (auto& n : rt.nodes) {
    for (uint32_t p = 0; p < n.spec->plugin->desc->output_count; ++p)
      if (!n.outputs[p].schema)
        spdlog::warn(
            "node '{}': output '{}' has schema '{}' unknown to this host; it is not routed",
            n.spec->name, n.spec->plugin->desc->outputs[p].name,
            n.spec->plugin->desc->outputs[p].schema);
  }

  // ---- lifecycle: create, configure, activate
  int result = kExitOk;
  std::vector<NodeRt*> created;
  for (auto& n : rt.nodes) {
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
    char err[512] = {0};
    n.inst = n.spec->plugin->library->factory->create(n.spec->plugin_id.c_str(), &n.host, err,
                                                      sizeof err);
    if (!n.inst) {
      spdlog::error("node '{}': cannot create {}: {}", n.spec->name, n.spec->plugin_id, err);
      result = kExitRuntime;
      break;
    }
    created.push_back(&n);
  }
  auto lifecycle = [&](const char* what,
                       pel_status_t (*const pel_plugin_t::*fn)(const pel_plugin_t*)) {
    for (NodeRt* n : created) {
      pel_status_t st = (n->inst->*fn)(n->inst);
      if (st != PEL_OK) {
        spdlog::error("node '{}' ({}): {} failed: {}", n->spec->name, n->spec->plugin_id, what,
                      n->inst->last_error(n->inst));
        return false;
      }
    }
    return true;
  };
  if (result == kExitOk) {
    if (!lifecycle("configure", &pel_plugin_t::configure)) result = kExitConfig;
  }
  if (result == kExitOk) {
    for (NodeRt* n : created) {
      pel_status_t st = n->inst->activate(n->inst);
      if (st != PEL_OK) {
        spdlog::error("node '{}' ({}): activate failed: {}", n->spec->name, n->spec->plugin_id,
                      n->inst->last_error(n->inst));
        result = kExitRuntime;
        break;
      }
      n->active = true;
    }
  }

  // ---- scheduler
  const int64_t duration_ns = clock.duration_s > 0 ? std::llround(clock.duration_s * 1e9) : -1;
  auto t0 = std::chrono::steady_clock::now();
  uint64_t ticks = 0;
  if (result == kExitOk) {
    for (;;) {
      if (g_stop_requested.load()) {
        rt.stop = true;
        rt.stop_reason = "interrupted";
        result = kExitInterrupted;
      }
      if (rt.stop) break;
      int64_t next = INT64_MAX;
      for (auto& n : rt.nodes)
        if (n.active && n.period_ns > 0) next = std::min(next, n.next_due);
      if (!rt.delayed.empty()) next = std::min(next, rt.now + 1);
      if (next == INT64_MAX) {
        rt.stop_reason = "no periodic node left to run";
        break;
      }
      if (duration_ns >= 0 && next > duration_ns) {
        rt.stop_reason = "duration reached";
        break;
      }
      if (rt.wall || clock.realtime_factor > 0) {
        double f = rt.wall ? 1.0 : clock.realtime_factor;
        auto target = t0 + std::chrono::nanoseconds(int64_t(double(next) / f));
        // Sleep in slices so that SIGINT is honoured promptly.
        while (std::chrono::steady_clock::now() < target && !g_stop_requested.load())
          std::this_thread::sleep_until(
              std::min(target, std::chrono::steady_clock::now() + std::chrono::milliseconds(50)));
      }
      rt.now = next;
      ticks++;
      if (!rt.delayed.empty()) {
        for (auto& d : rt.delayed) rt.queue.push_back(std::move(d));
        rt.delayed.clear();
        rt.drain();
      }
      for (auto& n : rt.nodes) {
        if (rt.failure) break;
        if (!n.active || n.period_ns <= 0 || n.next_due != rt.now) continue;
        n.ticks++;
        n.periodic_steps++;
        rt.handle(n, n.inst->step(n.inst, rt.clock_now()), "step");
        // Integer schedule: phase 0 plus k periods, so that rates never drift.
        n.next_due = int64_t(n.periodic_steps * uint64_t(n.period_ns));
        rt.drain();
      }
    }
    if (rt.failure) result = rt.failure;
    spdlog::info("run ended at t = {:.3f} s: {}", double(rt.now) * 1e-9, rt.stop_reason);
  }
  // ---- shutdown: deactivate, destroy (reverse order), then flush the recording
  for (auto it = created.rbegin(); it != created.rend(); ++it) {
    NodeRt* n = *it;
    if (n->active) {
      n->active = false;
      if (n->inst->deactivate(n->inst) != PEL_OK)
        spdlog::warn("node '{}': deactivate failed: {}", n->spec->name,
                     n->inst->last_error(n->inst));
    }
  }
  rt.drain();  // messages published during deactivate go to the recording only
  for (auto it = created.rbegin(); it != created.rend(); ++it) (*it)->inst->destroy((*it)->inst);
  if (rt.recording) rt.rec.close();
  double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  spdlog::debug("{} ticks, {} messages delivered, {:.3f} s wall", ticks, rt.delivered, wall_s);
  if (!record.empty() && result != kExitConfig) spdlog::info("recording: {}", record);
  return result;
}

}  // namespace pelorus::host
