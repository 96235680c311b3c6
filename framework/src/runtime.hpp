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
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "graph.hpp"

namespace pelorus::host {

struct RunOptions {
  std::string clock_mode;       // overrides the graph's clock if non-empty
  double duration_s = -1;       // < 0: the graph's
  double realtime_factor = -1;  // < 0: the graph's
  int64_t seed = -1;            // < 0: the graph's
  std::string record_path;      // empty: the graph's (if any)
  bool no_record = false;
  std::vector<std::string> record_exclude;  // extra topic globs to leave out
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

int run_graph(Graph& graph, const RunOptions& options);

}  // namespace pelorus::host
