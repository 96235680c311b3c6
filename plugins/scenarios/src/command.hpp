// `pelorus scenarios generate`: the command line of the encounter generator
// (libs/scenario generator.hpp). Kept out of the plugin's module file so that
// tests can call it without the host.
#pragma once

#include <string>
#include <vector>

#include "pelorus/scenario/generator.hpp"

namespace pelorus::scenarios {

extern const char* kUsage;

struct GenerateOptions {
  scenario::GeneratorParams params;
  std::string out_dir;
  std::string vessel = "configs/vessels/telemetron.yaml";
  bool force = false;  // write into a folder that already has scenarios
};

/// Parses `generate ...` arguments (without the word "generate"). Throws
/// std::invalid_argument naming the bad option or value.
GenerateOptions parse_generate_args(const std::vector<std::string>& args, bool& help);

/// Loads the own ship's vessel file into `o.params` (absolute path, hull size)
/// and refuses speeds its model cannot sail at full thrust. Throws
/// std::runtime_error naming the file.
void resolve_vessel(GenerateOptions& o);

/// Entry point: args[0] is the subcommand. Returns the process exit code
/// (0 ok, 1 usage error, 2 bad vessel file or output folder).
int scenarios_main(const std::vector<std::string>& args);

}  // namespace pelorus::scenarios
