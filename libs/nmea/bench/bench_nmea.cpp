// Throughput of the stream decoder on the libais corpus, against a baseline of
// only framing + checksum (parse_sentence) on the same lines in the same run.
#include <benchmark/benchmark.h>

#include <fstream>
#include <string>
#include <vector>

#include "pelorus/nmea/stream.hpp"

namespace {
std::vector<std::string> corpus() {
  std::vector<std::string> out;
  std::ifstream in(std::string(PELORUS_DATA_DIR) + "/libais/test.aivdm");
  std::string l;
  while (std::getline(in, l)) out.push_back(l);
  return out;
}

void BM_FramingOnly(benchmark::State& st) {
  auto lines = corpus();
  for (auto _ : st) {
    for (const auto& l : lines) benchmark::DoNotOptimize(pelorus::nmea::parse_sentence(l));
  }
  st.SetItemsProcessed(static_cast<int64_t>(st.iterations() * lines.size()));
}
BENCHMARK(BM_FramingOnly);

void BM_FullDecode(benchmark::State& st) {
  auto lines = corpus();
  for (auto _ : st) {
    pelorus::nmea::StreamDecoder d;
    for (const auto& l : lines) benchmark::DoNotOptimize(d.feed_line(l));
  }
  st.SetItemsProcessed(static_cast<int64_t>(st.iterations() * lines.size()));
}
BENCHMARK(BM_FullDecode);
}  // namespace

BENCHMARK_MAIN();
