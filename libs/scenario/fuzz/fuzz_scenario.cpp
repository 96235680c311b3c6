// libFuzzer target: the scenario parser (both formats) on arbitrary text.
// A refusal is a ScenarioError; anything else escaping, a crash or a hang is a bug.
#include <cstdint>
#include <pelorus/scenario/loader.hpp>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    pelorus::scenario::parse_scenario(text, "/tmp/fuzz_scenario.yaml");
  } catch (const pelorus::scenario::ScenarioError&) {
  }
  return 0;
}
