// Fuzz entry point shared by the libFuzzer build (nmea_fuzz) and the bounded
// deterministic replay test that runs in CI with any compiler.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "pelorus/nmea/stream.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace pelorus::nmea;
  std::string_view bytes(reinterpret_cast<const char*>(data), size);
  LineSplitter split;
  StreamDecoder dec;
  std::vector<LineSplitter::Line> lines;
  split.feed(bytes, lines);
  if (auto tail = split.finish()) lines.push_back(*tail);
  for (const auto& l : lines) {
    for (const auto& e : dec.feed_line(l.text)) (void)dump_line(e.to_json());
  }
  for (const auto& e : dec.finish()) (void)dump_line(e.to_json());
  // The raw payload decoder directly too, with every fill value.
  for (int fill = 0; fill <= 5; ++fill) {
    auto d = decode_ais_payload(bytes.substr(0, 200), fill);
    if (d.message) {
      (void)summarize(*d.message);
      (void)dump_line(*d.message);
    }
  }
  return 0;
}
