// Runs a resolved graph: creates and configures the instances, drives the
// deterministic single-threaded scheduler on the simulated or wall clock,
// routes and records every message, and shuts everything down in order.
//
// Order within a tick (documented contract):
//  1. messages on delayed connections from earlier ticks are delivered;
//  2. the periodic nodes due at this time step, in graph order (topological,
//     then declaration order); after each step the message queue is drained:
//     each message goes to its subscribers in publish order via on_input, and a
//     node whose trigger input received the message steps right after;
//     messages published meanwhile join the end of the queue.
//
// Distributed runs (`--process NAME` on a graph with `processes:`): only the
// local nodes run; a connection from a local to a remote node is written to
// the graph's transport, one from a remote node is read from it. Such a
// connection behaves like a delayed one: a message published at tick t
// reaches the other process at the beginning of its next tick. On the
// simulated clock the processes run in lockstep (see "shared clock" in
// runtime.cpp): each tick they exchange a control message with their next due
// time and how many messages they wrote on each connection; every process
// then takes the earliest time as the next tick and delivers exactly the
// messages written before it, so a distributed run is deterministic. On the
// wall clock each process keeps its own clock and delivers what arrived.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "graph.hpp"

namespace pelorus::host {

struct RunOptions {
  std::optional<ClockMode> clock_mode;  // overrides the graph's clock if set
  double duration_s = -1;               // < 0: the graph's
  double realtime_factor = -1;          // < 0: the graph's
  int64_t seed = -1;                    // < 0: the graph's
  std::string record_path;              // empty: the graph's (if any)
  bool no_record = false;
  std::vector<std::string> record_exclude;  // extra topic globs to leave out
  // Distributed runs: run only the nodes placed in this process (empty = the
  // whole graph in this process, placement ignored).
  std::string process;
  std::string foxglove_ws;     // "[HOST:]PORT": serve the Foxglove views live (empty = no)
  double peer_timeout_s = 60;  // sim clock: give up on a silent or missing peer after this long
};

enum ExitCode {
  kExitOk = 0,
  kExitUsage = 1,
  kExitConfig = 2,
  kExitPluginLoad = 3,
  kExitRuntime = 4,
  kExitInterrupted = 130
};

/// Set from a signal handler; the scheduler stops after the current tick.
extern std::atomic<bool> g_stop_requested;
/// The node and plugin call in progress (null between calls), for the signal handler.
extern std::atomic<const char*> g_current_node;
extern std::atomic<const char*> g_current_call;
/// True once the nodes are created: a first signal then stops the run cleanly
/// (before that, nothing needs flushing and the process exits at once).
extern std::atomic<bool> g_running;

int run_graph(Graph& graph, const RunOptions& options);

}  // namespace pelorus::host
