// `pelorus scenarios generate` through the real host: the files it writes load
// with the ordinary loader, two runs with one seed give identical bytes, and
// bad input (unknown type, missing option, a speed the vessel model cannot
// sail, a folder that already holds scenarios) is refused with a message.
#include "command.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "pelorus/scenario/loader.hpp"
#include "process.hpp"

namespace fs = std::filesystem;

namespace {

using pelorus_test::bin;

using pelorus_test::slurp;

// Runs the host from the source tree (the default vessel path is relative to
// it); returns the exit code and the combined output.
int run(const std::string& args, std::string* out) {
  // CTest runs the tests of this file in parallel processes: one log and one
  // folder per process, or one test reads the other's output.
  const fs::path log = fs::path(PELORUS_BINARY_DIR) / "test-tmp" /
                       ("scenarios_cmd_" + std::to_string(::getpid()) + ".log");
  fs::create_directories(log.parent_path());
  const std::string cmd = "cd '" + std::string(PELORUS_SOURCE_DIR) + "' && '" + bin() +
                          "' scenarios " + args + " > '" + log.string() + "' 2>&1";
  const int st = std::system(cmd.c_str());
  *out = slurp(log);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

const fs::path kTmp =
    fs::path(PELORUS_BINARY_DIR) / "test-tmp" / ("scenarios_cmd_" + std::to_string(::getpid()));

}  // namespace

TEST(ScenariosCommand, GeneratesLoadableDeterministicSuites) {
  fs::remove_all(kTmp);
  std::string out;
  const std::string common = "generate --types HO,CR_GW,CR_SO,OT_ing,OT_en,MS --count 12 --seed 9 ";
  ASSERT_EQ(run(common + "--out '" + (kTmp / "a").string() + "'", &out), 0) << out;
  ASSERT_EQ(run(common + "--out '" + (kTmp / "b").string() + "'", &out), 0) << out;
  int files = 0;
  for (const auto& f : fs::directory_iterator(kTmp / "a")) {
    if (f.path().extension() != ".yaml") continue;
    ++files;
    EXPECT_NO_THROW(pelorus::scenario::load_scenario(f.path().string())) << f.path();
    EXPECT_EQ(slurp(f.path()), slurp(kTmp / "b" / f.path().filename())) << f.path();
  }
  EXPECT_EQ(files, 12);
  EXPECT_EQ(slurp(kTmp / "a" / "labels.json"), slurp(kTmp / "b" / "labels.json"));
  EXPECT_NE(slurp(kTmp / "a" / "labels.json").find("\"ms_005\": {\"type\": \"MS\""),
            std::string::npos);
  // The vessel path is relative to the scenario folder, so the suite can move with the tree.
  EXPECT_NE(slurp(kTmp / "a" / "ho_000.yaml").find("vessel: \"../"), std::string::npos);
}

TEST(ScenariosCommand, RefusesBadInput) {
  std::string out;
  EXPECT_EQ(run("generate --types HO,XX --count 2 --seed 1 --out /tmp/x", &out), 1);
  EXPECT_NE(out.find("unknown type 'XX'"), std::string::npos) << out;
  EXPECT_EQ(run("generate --types HO --seed 1 --out /tmp/x", &out), 1);
  EXPECT_NE(out.find("--count is required"), std::string::npos) << out;
  EXPECT_EQ(run("generate --types HO --count 2 --seed 1.5 --out /tmp/x", &out), 1);
  EXPECT_EQ(run("frobnicate", &out), 1);
  EXPECT_NE(out.find("unknown subcommand"), std::string::npos) << out;
  // Telemetron reaches 9.67 m/s at full thrust.
  EXPECT_EQ(run("generate --types HO --count 2 --seed 1 --own-speed 3:12 --out '" +
                    (kTmp / "fast").string() + "'",
                &out),
            2);
  EXPECT_NE(out.find("full thrust"), std::string::npos) << out;
  fs::remove_all(kTmp / "twice");
  ASSERT_EQ(
      run("generate --types HO --count 1 --seed 1 --out '" + (kTmp / "twice").string() + "'", &out),
      0)
      << out;
  EXPECT_EQ(
      run("generate --types HO --count 1 --seed 1 --out '" + (kTmp / "twice").string() + "'", &out),
      2);
  EXPECT_NE(out.find("already holds scenarios"), std::string::npos) << out;
  EXPECT_EQ(run("generate --types HO --count 1 --seed 1 --force --out '" +
                    (kTmp / "twice").string() + "'",
                &out),
            0)
      << out;
}

TEST(ScenariosCommand, ParsesOptions) {
  bool help = false;
  auto o = pelorus::scenarios::parse_generate_args(
      {"--types", "OT_en,MS", "--count", "4", "--seed", "77", "--out", "d", "--own-speed", "4:6",
       "--tcpa", "200:400", "--d-safe", "300", "--non-cooperating", "0.5"},
      help);
  EXPECT_FALSE(help);
  ASSERT_EQ(o.params.types.size(), 2u);
  EXPECT_EQ(o.params.types[1], pelorus::scenario::EncounterType::kMultiShip);
  EXPECT_EQ(o.params.count, 4);
  EXPECT_EQ(o.params.seed, 77u);
  EXPECT_DOUBLE_EQ(o.params.own_speed_max_mps, 6);
  EXPECT_DOUBLE_EQ(o.params.tcpa_min_s, 200);
  EXPECT_DOUBLE_EQ(o.params.d_safe_m, 300);
  EXPECT_DOUBLE_EQ(o.params.non_cooperating_share, 0.5);
  EXPECT_THROW(pelorus::scenarios::parse_generate_args({"--types", "HO", "--count", "2", "--seed",
                                                        "1", "--out", "d", "--own-speed", "6:4"},
                                                       help),
               std::invalid_argument);
}
