// libFuzzer target: the graph loader and resolver on arbitrary YAML (includes,
// vars, clock, --set overrides, connections), with no plugins on the path, so
// every node is "unknown" but every other rule runs. Must never crash or hang.
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "graph.hpp"
#include "loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string dir = [] {
    std::string d = "/tmp/pelorus_fuzz_graph_" + std::to_string(getpid());
    std::filesystem::create_directories(d);
    // An include target, so that 'include: [b.yaml]' in an input has something to read.
    std::ofstream(d + "/b.yaml") << "vars: {x: 1}\nclock: {seed: 2}\n";
    return d;
  }();
  const std::string path = dir + "/g.yaml";
  {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  }
  std::vector<std::string> errors;
  static const std::vector<std::string> sets = {"vars.x=2", "clock.seed=3"};
  using namespace pelorus::host;
  RawGraph raw = load_raw_graph(path, size % 2 ? sets : std::vector<std::string>{}, errors);
  if (errors.empty()) {
    static PluginRegistry empty;
    Graph g = resolve_graph(raw, empty, errors);
    (void)g;
  }
  return 0;
}
