// Bounded, seeded mutation run of the fuzz entry point over the real corpora,
// so CI exercises the parsers on hostile input without libFuzzer.
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace {
std::string slurp(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace

TEST(NmeaFuzzReplay, SeededMutationsOfCorpusNeverCrash) {
  std::vector<std::string> seeds;
  for (const char* f : {"typeexamples.nmea", "tagblock.nmea", "test.aivdm"}) {
    std::string all = slurp(std::string(PELORUS_DATA_DIR) + "/libais/" + f);
    ASSERT_FALSE(all.empty()) << f;
    std::istringstream in(all);
    std::string l;
    while (std::getline(in, l)) seeds.push_back(l + "\n");
  }
  seeds.push_back("$GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,*47\n");
  seeds.push_back("$GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W*6A\n");
  std::mt19937_64 rng(20240601);
  const char kInteresting[] = ",*\\!$0123456789ABCDEFw`@:-\r\n\x00\xff";
  size_t runs = 0;
  for (int iter = 0; iter < 20000; ++iter) {
    std::string s = seeds[rng() % seeds.size()];
    if (rng() % 4 == 0) s += seeds[rng() % seeds.size()];
    int edits = 1 + static_cast<int>(rng() % 6);
    for (int e = 0; e < edits && !s.empty(); ++e) {
      size_t pos = rng() % s.size();
      switch (rng() % 5) {
        case 0:
          s[pos] = static_cast<char>(rng() & 0xff);
          break;
        case 1:
          s[pos] = kInteresting[rng() % (sizeof kInteresting - 1)];
          break;
        case 2:
          s.erase(pos, 1 + rng() % 8);
          break;
        case 3:
          s.insert(pos,
                   std::string(1 + rng() % 4, kInteresting[rng() % (sizeof kInteresting - 1)]));
          break;
        default:
          s.insert(pos, s.substr(rng() % s.size(), rng() % 16));
          break;
      }
    }
    LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(s.data()), s.size());
    ++runs;
  }
  EXPECT_EQ(runs, 20000u);
}
