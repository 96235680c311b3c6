// End-to-end tests of the host through the `pelorus` binary: graph validation
// errors with locations, scheduling, recording determinism, ABI refusal,
// fault isolation, export, and plugins built with another compiler.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "process.hpp"

namespace fs = std::filesystem;
using pelorus_test::bin;
using pelorus_test::slurp;
using pelorus_test::wait_exit;

namespace {

struct Result {
  int code;
  std::string out;
};

const std::string kTestPlugins = std::string(PELORUS_BINARY_DIR) + "/test-plugins";
const std::string kConfigs = std::string(PELORUS_SOURCE_DIR) + "/tests/framework/configs";

Result sh(const std::string& cmd) {
  Result r{0, {}};
  r.out = pelorus_test::sh(cmd, &r.code);
  return r;
}

Result pelorus(const std::string& args) {
  return sh("cd " + fs::temp_directory_path().string() + " && PELORUS_PLUGIN_PATH=" + kTestPlugins +
            " " + bin() + " " + args);
}

std::string tmpdir(const std::string& name) {
  auto d = fs::temp_directory_path() / ("pelorus_fw_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

std::string write(const std::string& dir, const std::string& name, const std::string& text) {
  std::string p = dir + "/" + name;
  std::ofstream(p) << text;
  return p;
}

// What the test sink (plugins/test_nodes.cpp) writes at deactivate: the messages it got, the
// last value and the tracks of the last message.
struct SinkOutput {
  long count = 0;
  double last = 0, tracks = 0;
};
SinkOutput read_sink(const std::string& path) {
  std::istringstream s(slurp(path));
  SinkOutput o;
  s >> o.count >> o.last >> o.tracks;
  return o;
}

const char* kGood = R"(nodes:
  source: {plugin: org.pelorus.test.counter, rate_hz: 10}
  p: {plugin: org.pelorus.test.params, params: {needed: 0.5}}
connections:
  - {from: source.out, to: p.in}
)";

}  // namespace

TEST(FrameworkValidate, GoodConfigValidates) {
  auto d = tmpdir("good");
  auto r = pelorus("validate " + write(d, "g.yaml", kGood));
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("valid"), std::string::npos) << r.out;
}

struct BadCase {
  const char* name;
  const char* yaml;
  const char* expect_location;  // ":line:col"
  const char* expect_text;
};

class FrameworkBadConfig : public ::testing::TestWithParam<BadCase> {};

TEST_P(FrameworkBadConfig, RejectedWithLocationAndReason) {
  const auto& c = GetParam();
  auto d = tmpdir(c.name);
  std::string file = write(d, std::string(c.name) + ".yaml", c.yaml);
  auto r = pelorus("validate " + file);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find(file + c.expect_location), std::string::npos)
      << "expected location " << c.expect_location << " in:\n"
      << r.out;
  EXPECT_NE(r.out.find(c.expect_text), std::string::npos)
      << "expected '" << c.expect_text << "' in:\n"
      << r.out;
}

INSTANTIATE_TEST_SUITE_P(
    AllClasses, FrameworkBadConfig,
    ::testing::Values(
        BadCase{"unknown_top_key", "nodez: {}\n", ":1:1", "unknown key 'nodez'"},
        BadCase{"unknown_node_key", "nodes:\n  a: {plugin: org.pelorus.test.counter, rate: 3}\n",
                ":2:41", "unknown key 'rate'"},
        BadCase{"unknown_plugin", "nodes:\n  a:\n    plugin: org.example.nope\n", ":3:13",
                "unknown plugin id 'org.example.nope'"},
        BadCase{"missing_input",
                "nodes:\n  p: {plugin: org.pelorus.test.params, params: {needed: 0}}\n", ":2:3",
                "required input 'in'"},
        BadCase{"wired_twice",
                "nodes:\n  a: {plugin: org.pelorus.test.counter, rate_hz: 1}\n  b: {plugin: "
                "org.pelorus.test.counter, rate_hz: 1}\n"
                "  p: {plugin: org.pelorus.test.params, params: {needed: 0}}\nconnections:\n"
                "  - {from: a.out, to: p.in}\n  - {from: b.out, to: p.in}\n",
                ":7:5", "already wired at"},
        BadCase{"type_mismatch",
                "nodes:\n  a: {plugin: org.pelorus.test.counter, rate_hz: 1}\n  r: {plugin: "
                "org.pelorus.test.relay}\n"
                "connections:\n  - {from: a.tracks, to: r.in}\n",
                ":5:5", "type mismatch"},
        BadCase{"unknown_port",
                "nodes:\n  a: {plugin: org.pelorus.test.counter, rate_hz: 1}\n  r: {plugin: "
                "org.pelorus.test.relay}\n"
                "connections:\n  - {from: a.outt, to: r.in}\n",
                ":5:12", "'outt' is not an output"},
        BadCase{"cycle",
                "nodes:\n  a: {plugin: org.pelorus.test.relay, trigger: in}\n  b: {plugin: "
                "org.pelorus.test.relay, trigger: in}\n"
                "connections:\n  - {from: a.out, to: b.in}\n  - {from: b.out, to: a.in}\n",
                ":", "cycle without a declared delay"},
        BadCase{"param_type",
                "nodes:\n  s: {plugin: org.pelorus.test.counter, rate_hz: 1}\n  p:\n    plugin: "
                "org.pelorus.test.params\n"
                "    params: {needed: 0, gain: abc}\nconnections:\n  - {from: s.out, to: p.in}\n",
                ":5:25", "parameter 'gain' must be a number"},
        BadCase{"param_range",
                "nodes:\n  s: {plugin: org.pelorus.test.counter, rate_hz: 1}\n  p:\n    plugin: "
                "org.pelorus.test.params\n"
                "    params:\n      needed: 0\n      count: 9\nconnections:\n  - {from: s.out, to: "
                "p.in}\n",
                ":7:7", "out of range [1, 5]"},
        BadCase{"param_nan",
                "nodes:\n  s: {plugin: org.pelorus.test.counter, rate_hz: 1}\n  p:\n    plugin: "
                "org.pelorus.test.params\n"
                "    params: {needed: .nan}\nconnections:\n  - {from: s.out, to: p.in}\n",
                ":5:14", "must be finite"},
        BadCase{"param_missing",
                "nodes:\n  s: {plugin: org.pelorus.test.counter, rate_hz: 1}\n  p: {plugin: "
                "org.pelorus.test.params}\n"
                "connections:\n  - {from: s.out, to: p.in}\n",
                ":3:3", "required parameter 'needed'"},
        BadCase{"param_unknown",
                "nodes:\n  s: {plugin: org.pelorus.test.counter, rate_hz: 1, params: {gainz: 1}}\n",
                ":2:62", "unknown parameter 'gainz'"},
        BadCase{"bad_rate", "nodes:\n  s: {plugin: org.pelorus.test.counter, rate_hz: -2}\n",
                ":2:50", "rate_hz must be a number"},
        BadCase{"bad_trigger", "nodes:\n  r: {plugin: org.pelorus.test.relay, trigger: nope}\n",
                ":2:48", "trigger 'nope' is not an input"},
        BadCase{"yaml_syntax", "nodes:\n  a: {plugin: [\n", ":3:1", "YAML syntax error"},
        BadCase{"unknown_var",
                "nodes:\n  s: {plugin: org.pelorus.test.counter, rate_hz: \"${speed}\"}\n",
                ":2:", "unknown variable '${speed}'"}),
    [](const ::testing::TestParamInfo<BadCase>& i) { return std::string(i.param.name); });

TEST(FrameworkRun, PipelineRunsTriggersAndStops) {
  auto d = tmpdir("pipeline");
  auto r =
      pelorus("run " + kConfigs + "/pipeline.yaml --set vars.out=" + d + "/sink.txt --no-record");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto [count, last, tracks] = read_sink(d + "/sink.txt");
  // 10 s at 10 Hz with phase 0: steps at 0.0 .. 10.0 s inclusive of the first, exclusive past the
  // end.
  EXPECT_EQ(count, 101);
  EXPECT_DOUBLE_EQ(last, 101 + 100);  // the relay adds 100 to the source's count
  EXPECT_EQ(tracks, 3 * 101);
}

TEST(FrameworkRun, PathVariablesAreDeclaredNotGuessed) {
  // `!path` makes a variable a path relative to the file that sets it (the working directory
  // for --set, also when --set overrides a declared path). Any other value stays the text it
  // is, even if it names a file next to its file (no guess by content).
  auto d = tmpdir("pathvars");
  fs::create_directories(d + "/sub");
  std::ofstream(d + "/sub/base.yaml")
      << "vars: {out: !path sink.txt, plain: base.yaml}\n"
      << "nodes:\n  source: {plugin: org.pelorus.test.counter, rate_hz: 10, params: "
         "{stop_after: 3}}\n";
  const std::string base_text = slurp(d + "/sub/base.yaml");
  std::ofstream(d + "/top.yaml")
      << "include: sub/base.yaml\n"
      << "nodes:\n  a: {plugin: org.pelorus.test.sink, params: {out_file: \"${out}\"}}\n"
      << "  b: {plugin: org.pelorus.test.sink, params: {out_file: \"${plain}\"}}\n"
      << "connections:\n  - {from: source.out, to: a.in}\n  - {from: source.out, to: b.in}\n";
  auto r = pelorus("run " + d + "/top.yaml --no-record");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(fs::exists(d + "/sub/sink.txt")) << "relative to sub/base.yaml, which sets it";
  EXPECT_TRUE(fs::exists(d + "/base.yaml")) << "a plain value, relative to top.yaml's param";
  EXPECT_EQ(slurp(d + "/sub/base.yaml"), base_text) << "the included file was not overwritten";
  r = sh("cd " + d + " && PELORUS_PLUGIN_PATH=" + kTestPlugins + " " + bin() + " run " + d +
         "/top.yaml --no-record --set vars.out=from_cwd.txt");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(fs::exists(d + "/from_cwd.txt")) << r.out;
}

TEST(FrameworkRun, OverlayChangesOneValue) {
  auto d = tmpdir("overlay");
  auto r = pelorus("run " + kConfigs + "/pipeline-overlay.yaml --set vars.out=" + d +
                   "/sink.txt --duration 1");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto [count, last, tracks] = read_sink(d + "/sink.txt");
  EXPECT_EQ(count, 11);
  EXPECT_DOUBLE_EQ(last, 11 + 1000);
}

TEST(FrameworkRun, SeedVariableAndConditionalValues) {
  // ${seed} is the run seed (clock.seed, overridden by --seed); "A == B ? X : Y" picks a value.
  auto d = tmpdir("ternary");
  {
    std::ofstream f(d + "/g.yaml");
    f << "include: " << kConfigs << "/pipeline.yaml\n"
      << "vars: {size: small}\n"
      << "nodes:\n  relay: {params: {add: \"${size} == big ? 1000 : ${seed}\"}}\n";
  }
  auto last_of = [&](const std::string& extra) {
    auto r =
        pelorus("run " + d + "/g.yaml --set vars.out=" + d + "/sink.txt --duration 1 " + extra);
    EXPECT_EQ(r.code, 0) << r.out;
    const auto [count, last, tracks] = read_sink(d + "/sink.txt");
    return last;
  };
  EXPECT_DOUBLE_EQ(last_of(""), 11 + 7);  // pipeline.yaml's clock.seed
  EXPECT_DOUBLE_EQ(last_of("--seed 42"), 11 + 42);
  EXPECT_DOUBLE_EQ(last_of("--set vars.size=big --seed 42"), 11 + 1000);
  {
    std::ofstream f(d + "/bad.yaml");
    f << "include: " << kConfigs << "/pipeline.yaml\n"
      << "nodes:\n  relay: {params: {add: \"${seed} ? 1 : 2\"}}\n";
  }
  auto r = pelorus("validate " + d + "/bad.yaml");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("needs 'a == b' or 'a != b'"), std::string::npos) << r.out;
}

TEST(FrameworkRun, SetOverridesParamAndRequestStop) {
  auto d = tmpdir("stop");
  auto r = pelorus("run " + kConfigs + "/pipeline.yaml --set vars.out=" + d +
                   "/sink.txt --set source.stop_after=5");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("requested stop"), std::string::npos) << r.out;
  const long count = read_sink(d + "/sink.txt").count;
  EXPECT_EQ(count, 5);
}

TEST(FrameworkRecord, SameSeedGivesByteIdenticalRecordings) {
  auto d = tmpdir("determinism");
  for (const char* n : {"a", "b"}) {
    auto r = pelorus("run " + kConfigs + "/pipeline.yaml --set vars.out=" + d +
                     "/s.txt --seed 3 --record " + d + "/" + n + ".mcap");
    ASSERT_EQ(r.code, 0) << r.out;
  }
  auto a = slurp(d + "/a.mcap"), b = slurp(d + "/b.mcap");
  ASSERT_GT(a.size(), 1000u);
  EXPECT_EQ(a, b);
  auto r = pelorus("run " + kConfigs + "/pipeline.yaml --set vars.out=" + d +
                   "/s.txt --seed 4 --record " + d + "/c.mcap");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(a, slurp(d + "/c.mcap")) << "the seed must reach the nodes";
  EXPECT_EQ(a.substr(0, 8), std::string("\x89MCAP0\r\n", 8));
  EXPECT_EQ(a.substr(a.size() - 8), std::string("\x89MCAP0\r\n", 8));
}

TEST(FrameworkRecord, ExportCsvAndJsonl) {
  auto d = tmpdir("export");
  auto r = pelorus("run " + kConfigs + "/pipeline.yaml --set vars.out=" + d +
                   "/s.txt --duration 1 --record " + d + "/r.mcap");
  ASSERT_EQ(r.code, 0) << r.out;
  auto l = pelorus("export " + d + "/r.mcap --list");
  EXPECT_NE(l.out.find("/relay/out"), std::string::npos) << l.out;
  auto csv = pelorus("export " + d + "/r.mcap --topic /relay/out --format csv");
  ASSERT_EQ(csv.code, 0) << csv.out;
  EXPECT_NE(csv.out.find("log_time_ns,header.stamp_ns,valid,north_m"), std::string::npos)
      << csv.out;
  EXPECT_NE(csv.out.find(",111,"), std::string::npos) << "last relay value 11 + 100:\n" << csv.out;
  auto js = pelorus("export " + d + "/r.mcap --topic /source/tracks --format jsonl");
  ASSERT_EQ(js.code, 0) << js.out;
  EXPECT_NE(js.out.find("\"tracks\": [{\"id\": 1"), std::string::npos) << js.out.substr(0, 500);
  auto bad = pelorus("export " + d + "/r.mcap --topic /nope");
  EXPECT_NE(bad.code, 0);
}

TEST(FrameworkAbi, OtherMajorVersionIsRefusedNamingFileAndVersions) {
  auto r =
      sh(bin() + " plugins --path " + std::string(PELORUS_BINARY_DIR) + "/test-plugins-badabi");
  EXPECT_EQ(r.code, 3) << r.out;
  EXPECT_NE(r.out.find("pelorus_test_bad_abi.so"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("plugin ABI 2.0 is incompatible with host ABI 1.2"), std::string::npos)
      << r.out;
  // A library built before 1.0 (0.1: factories without `self`) is refused too, not called.
  auto old =
      sh(bin() + " plugins --path " + std::string(PELORUS_BINARY_DIR) + "/test-plugins-oldabi");
  EXPECT_EQ(old.code, 3) << old.out;
  EXPECT_NE(
      old.out.find("pelorus_test_old_abi.so: plugin ABI 0.1 is incompatible with host ABI 1.2"),
      std::string::npos)
      << old.out;
  // A graph needing a plugin from a refused library exits with the load-error code.
  auto d = tmpdir("badabi");
  auto g = write(d, "g.yaml", "nodes:\n  x: {plugin: org.pelorus.test.whatever, rate_hz: 1}\n");
  auto v = sh(bin() + " validate " + g + " --plugin-path " + std::string(PELORUS_BINARY_DIR) +
              "/test-plugins-badabi");
  EXPECT_EQ(v.code, 3) << v.out;
}

TEST(FrameworkFaults, ThrowingStepStopsRunWithNodeName) {
  auto d = tmpdir("throw");
  auto g = write(
      d, "g.yaml",
      "nodes:\n  bad: {plugin: org.pelorus.test.faulty, rate_hz: 1, params: {mode: throw}}\n");
  auto r = pelorus("run " + g + " --duration 5");
  EXPECT_EQ(r.code, 4) << r.out;
  EXPECT_NE(r.out.find("[bad] step failed"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("step threw on purpose"), std::string::npos) << r.out;
}

TEST(FrameworkFaults, ContinuePolicyKeepsRunning) {
  auto d = tmpdir("continue");
  auto g = write(d, "g.yaml",
                 "nodes:\n  bad: {plugin: org.pelorus.test.faulty, rate_hz: 1, on_error: continue, "
                 "params: {mode: error}}\n"
                 "  src: {plugin: org.pelorus.test.counter, rate_hz: 1}\n  sink: {plugin: "
                 "org.pelorus.test.sink, params: {out_file: " +
                     d + "/s.txt}}\nconnections:\n  - {from: src.out, to: sink.in}\n");
  auto r = pelorus("run " + g + " --duration 4");
  EXPECT_EQ(r.code, 0) << r.out;
  const long count = read_sink(d + "/s.txt").count;
  EXPECT_EQ(count, 5);
}

TEST(FrameworkFaults, MalformedMessageIsRejectedNotCrashing) {
  auto d = tmpdir("malformed");
  auto g = write(
      d, "g.yaml",
      "nodes:\n  bad: {plugin: org.pelorus.test.faulty, rate_hz: 1, params: {mode: malformed}}\n");
  auto r = pelorus("run " + g + " --duration 3 --record " + d + "/r.mcap");
  EXPECT_EQ(r.code, 4) << r.out;
  EXPECT_NE(r.out.find("malformed message on output 'out'"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("null data pointer"), std::string::npos) << r.out;
  auto e = pelorus("export " + d + "/r.mcap --list");
  EXPECT_EQ(e.code, 0) << "the recording is still closed properly: " << e.out;
}

TEST(FrameworkFaults, FatalDeactivatesUnderContinuePolicy) {
  auto d = tmpdir("fatal");
  auto g = write(d, "g.yaml",
                 "nodes:\n  bad: {plugin: org.pelorus.test.faulty, rate_hz: 1, on_error: continue, "
                 "params: {mode: fatal}}\n"
                 "  src: {plugin: org.pelorus.test.counter, rate_hz: 1}\n");
  auto r = pelorus("run " + g + " --duration 3");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("node deactivated"), std::string::npos) << r.out;
}

TEST(FrameworkFaults, ConfigureFailureIsAConfigError) {
  auto d = tmpdir("cfgfail");
  auto g = write(
      d, "g.yaml",
      "nodes:\n  bad: {plugin: org.pelorus.test.faulty, rate_hz: 1, params: {mode: configure}}\n");
  auto r = pelorus("run " + g);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("node 'bad'"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("configure refused on purpose"), std::string::npos) << r.out;
}

TEST(FrameworkAbi, GrowableDescriptorsAreReadByTheirOwnSizeBothWays) {
  // Ports from a newer minor (larger struct_size: the host must use the plugin's stride) and
  // parameters from an older one (smaller: the host must not read past them); the plugin also
  // checks init(path), the host log extension, and get_param() into a shorter value struct.
  const std::string dir = std::string(PELORUS_BINARY_DIR) + "/test-plugins-abi";
  auto list = sh(bin() + " plugins --json --path " + dir);
  ASSERT_EQ(list.code, 0) << list.out;
  auto j = nlohmann::json::parse(list.out, nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << list.out;
  nlohmann::json p;
  for (const auto& e : j["plugins"])
    if (e["library"].get<std::string>().rfind(dir, 0) == 0) p = e;
  ASSERT_TRUE(p.is_object()) << "no plugin from " << dir << ":\n" << list.out;
  // Outputs were compiled with a larger struct_size (a newer minor), parameters with a
  // smaller one (an older minor): both arrays must read back element by element.
  ASSERT_EQ(p["outputs"].size(), 2u) << list.out;
  EXPECT_EQ(p["outputs"][0]["name"], "first");
  EXPECT_EQ(p["outputs"][0]["id"], 11);
  EXPECT_EQ(p["outputs"][0]["schema"], "pelorus.msg.NavState/1");
  EXPECT_EQ(p["outputs"][1]["name"], "second");
  EXPECT_EQ(p["outputs"][1]["id"], 22);
  EXPECT_EQ(p["outputs"][1]["schema"], "pelorus.msg.NavState/1");
  ASSERT_EQ(p["params"].size(), 2u) << list.out;
  EXPECT_EQ(p["params"][1]["name"], "label") << list.out;
  // Garbage lies after the old layout: a host reading past it would find choices there.
  EXPECT_FALSE(p["params"][1].contains("choices")) << list.out;
  auto d = tmpdir("grown");
  auto g = write(d, "g.yaml",
                 "nodes:\n  grown: {plugin: org.pelorus.test.grown, rate_hz: 10}\n"
                 "  sink: {plugin: org.pelorus.test.sink, params: {out_file: " +
                     d + "/s.txt}}\nconnections:\n  - {from: grown.second, to: sink.in}\n");
  auto r = sh("PELORUS_PLUGIN_PATH=" + kTestPlugins + ":" + dir + " " + bin() + " run " + g +
              " --no-record");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("grown: init path " + dir + "/pelorus_test_grown_abi.so"), std::string::npos)
      << r.out;
  EXPECT_EQ(slurp(d + "/s.txt").substr(0, 2), "3 ") << "three messages on the second output";
}

TEST(FrameworkAbi, ChoiceParametersAreListedAndCheckedWhereDeclared) {
  // A 1.2 plugin with parameter descriptors of a newer minor declares `mode` in {fast, slow};
  // a 1.1 plugin's descriptors end before the choices and its `mode` takes any string.
  const std::string dir = std::string(PELORUS_BINARY_DIR) + "/test-plugins-choice";
  auto list = sh(bin() + " plugins --json --path " + dir);
  ASSERT_EQ(list.code, 0) << list.out;
  auto j = nlohmann::json::parse(list.out, nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << list.out;
  std::map<std::string, nlohmann::json> by_id;
  for (const auto& e : j["plugins"]) by_id[e["id"].get<std::string>()] = e;
  ASSERT_TRUE(by_id.count("org.pelorus.test.choice") && by_id.count("org.pelorus.test.choice11"))
      << list.out;
  const auto& p12 = by_id["org.pelorus.test.choice"]["params"];
  const auto& p11 = by_id["org.pelorus.test.choice11"]["params"];
  ASSERT_EQ(p12.size(), 2u) << list.out;
  ASSERT_EQ(p11.size(), 2u) << list.out;
  EXPECT_EQ(p12[0]["choices"], nlohmann::json::array({"fast", "slow"})) << list.out;
  EXPECT_EQ(p12[1]["name"], "other") << "found with the plugin's stride";
  EXPECT_FALSE(p12[1].contains("choices")) << list.out;
  EXPECT_FALSE(p11[0].contains("choices")) << list.out;
  EXPECT_EQ(p11[1]["name"], "other");

  auto d = tmpdir("choice");
  auto bad = write(d, "bad.yaml",
                   "nodes:\n  a: {plugin: org.pelorus.test.choice, params: {mode: medium}}\n"
                   "  b: {plugin: org.pelorus.test.choice11, params: {mode: medium}}\n");
  auto v = sh(bin() + " validate " + bad + " --plugin-path " + dir);
  EXPECT_EQ(v.code, 2) << v.out;
  EXPECT_NE(v.out.find(bad + ":2:"), std::string::npos) << v.out;
  EXPECT_NE(v.out.find("node 'a': parameter 'mode' = 'medium' is not one of: fast, slow"),
            std::string::npos)
      << v.out;
  EXPECT_EQ(v.out.find("node 'b'"), std::string::npos) << "1.1 strings are not choices\n" << v.out;
  auto good = write(d, "good.yaml",
                    "nodes:\n  a: {plugin: org.pelorus.test.choice, params: {mode: fast}}\n");
  auto ok = sh(bin() + " validate " + good + " --plugin-path " + dir);
  EXPECT_EQ(ok.code, 0) << ok.out;

  // Choices declared without their list: the library is refused, naming the parameter.
  auto broken =
      sh(bin() + " plugins --path " + std::string(PELORUS_BINARY_DIR) + "/test-plugins-badchoice");
  EXPECT_EQ(broken.code, 3) << broken.out;
  EXPECT_NE(broken.out.find("pelorus_test_bad_choice.so"), std::string::npos) << broken.out;
  EXPECT_NE(broken.out.find("parameter 'mode': 2 choices declared but not all given"),
            std::string::npos)
      << broken.out;
}

TEST(FrameworkAbi, PluginBuiltWithClangAndLibcxxExchangesMessages) {
  std::string so = std::string(PELORUS_BINARY_DIR) + "/test-plugins-libcxx/pelorus_test_libcxx.so";
  if (!fs::exists(so)) GTEST_SKIP() << "clang++/libc++ not available at configure time";
  auto nm = sh("nm -D --defined-only " + so + " | grep -c ' _ZNSt3__1' || true");
  auto d = tmpdir("libcxx");
  // source (g++/libstdc++) -> relay from the libc++ build -> sink (g++).
  auto g = write(
      d, "g.yaml",
      "nodes:\n  src: {plugin: org.pelorus.test.counter, rate_hz: 1}\n"
      "  relay: {plugin: org.pelorus.testcxx.relay, trigger: in, params: {add: 5}}\n"
      "  sink: {plugin: org.pelorus.test.sink, params: {out_file: " +
          d +
          "/s.txt}}\n"
          "connections:\n  - {from: src.out, to: relay.in}\n  - {from: relay.out, to: sink.in}\n");
  auto r = sh("PELORUS_PLUGIN_PATH=" + kTestPlugins + ":" + std::string(PELORUS_BINARY_DIR) +
              "/test-plugins-libcxx " + bin() + " run " + g + " --duration 2");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto [count, last, tracks] = read_sink(d + "/s.txt");
  EXPECT_EQ(count, 3);
  EXPECT_DOUBLE_EQ(last, 3 + 5);
}

TEST(FrameworkCli, VersionAndHelp) {
  auto v = sh(bin() + " --version");
  EXPECT_EQ(v.code, 0);
  EXPECT_NE(v.out.find("ABI 1.2"), std::string::npos) << v.out;
  auto h = sh(bin() + " run --help");
  EXPECT_EQ(h.code, 0);
  EXPECT_NE(h.out.find("--duration"), std::string::npos);
  auto u = sh(bin() + " frobnicate");
  EXPECT_EQ(u.code, 1);
}

TEST(FrameworkRun, SigintFlushesRecordingOnWallClock) {
  auto d = tmpdir("sigint");
  std::string cmd = "cd " + d + " && (PELORUS_PLUGIN_PATH=" + kTestPlugins + " " + bin() + " run " +
                    kConfigs + "/pipeline.yaml --set vars.out=" + d +
                    "/s.txt --clock wall --duration 60 --record " + d +
                    "/r.mcap & pid=$!; sleep 1.5; kill -INT $pid; wait $pid; echo rc=$?)";
  auto r = sh(cmd);
  EXPECT_NE(r.out.find("rc=130"), std::string::npos) << r.out;
  auto e = pelorus("export " + d + "/r.mcap --list");
  EXPECT_EQ(e.code, 0) << e.out;
  EXPECT_NE(e.out.find("/relay/out"), std::string::npos) << e.out;
  const long count = read_sink(d + "/s.txt").count;
  // 10 Hz paced by the wall clock for ~1.5 s: clearly more than one and far fewer than 600 steps.
  EXPECT_GT(count, 3);
  EXPECT_LT(count, 100);
}

TEST(FrameworkCli, PluginsListsEveryInTreePlugin) {
  auto r = sh(bin() + " plugins --json");
  ASSERT_EQ(r.code, 0) << r.out;
  for (const auto& e : fs::directory_iterator(std::string(PELORUS_SOURCE_DIR) + "/plugins")) {
    if (!fs::exists(e.path() / "CMakeLists.txt")) continue;
    std::string lib = "pelorus_" + e.path().filename().string() + ".so";
    EXPECT_NE(r.out.find(lib), std::string::npos) << lib << " is not listed:\n" << r.out;
  }
  auto v = sh(bin() + " validate " + std::string(PELORUS_SOURCE_DIR) + "/configs/default.yaml");
  EXPECT_EQ(v.code, 0) << v.out;
}

TEST(FrameworkCli, ManifestIsGeneratedFromOneLibraryAndRefusesOthers) {
  const std::string lib = std::string(PELORUS_PLUGIN_DIR) + "/pelorus_autopilot_pd.so";
  auto r = sh(bin() + " plugins --manifest " + lib);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(
      r.out.rfind("# Generated from the descriptors compiled into pelorus_autopilot_pd.so", 0), 0u)
      << r.out;
  EXPECT_NE(r.out.find("id: org.pelorus.autopilot_pd"), std::string::npos) << r.out;
  // Only this library: no plugin of another library leaks in from the plugin path.
  EXPECT_EQ(r.out.find("org.pelorus.sbmpc"), std::string::npos) << r.out;
  auto bad = sh(bin() + " plugins --manifest " + std::string(PELORUS_SOURCE_DIR) + "/README.md");
  EXPECT_NE(bad.code, 0) << bad.out;
  EXPECT_NE(bad.out.find("README.md"), std::string::npos) << bad.out;
}

TEST(FrameworkRecord, ExcludedTopicsAreNotRecorded) {
  auto d = tmpdir("exclude");
  auto g = write(d, "g.yaml",
                 "include: " + kConfigs + "/pipeline.yaml\nrecord_exclude: [/source/track*]\n");
  auto r = pelorus("run " + g + " --set vars.out=" + d + "/s.txt --duration 1 --record " + d +
                   "/r.mcap --record-exclude /relay/*");
  ASSERT_EQ(r.code, 0) << r.out;
  auto l = pelorus("export " + d + "/r.mcap --list");
  EXPECT_NE(l.out.find("/source/out"), std::string::npos) << l.out;
  EXPECT_EQ(l.out.find("/source/tracks"), std::string::npos) << l.out;
  EXPECT_EQ(l.out.find("/relay/out"), std::string::npos) << l.out;
  // Excluded topics are still delivered: the sink saw the relay's messages.
  const long count = read_sink(d + "/s.txt").count;
  EXPECT_EQ(count, 11);
}

// ---- distributed runs (placement in processes, the shared clock, link status)

namespace {

std::string split_args(const std::string& d) {
  return kConfigs + "/split.yaml --set vars.spool=" + d + "/spool --set vars.out=" + d +
         "/sink.txt";
}

// Starts `args` in the background; returns the pid.
pid_t spawn(const std::string& args, const std::string& log) {
  return pelorus_test::spawn("cd " + fs::temp_directory_path().string() +
                             " && PELORUS_PLUGIN_PATH=" + kTestPlugins + " exec " + bin() + " " +
                             args + " > " + log + " 2>&1");
}

}  // namespace

TEST(FrameworkDistributed, ValidateReportsPlacement) {
  auto d = tmpdir("split_validate");
  auto r = pelorus("validate " + split_args(d));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("processes: a (1 nodes), b (2 nodes)"), std::string::npos) << r.out;
}

TEST(FrameworkDistributed, TwoProcessesMatchTheSingleProcessTwinExactly) {
  auto d = tmpdir("split_run");
  pid_t b = spawn("run " + split_args(d) + " --process b --record " + d + "/b.mcap", d + "/b.log");
  auto a = pelorus("run " + split_args(d) + " --process a --record " + d + "/a.mcap");
  int rb = wait_exit(b);
  ASSERT_EQ(a.code, 0) << a.out;
  ASSERT_EQ(rb, 0) << slurp(d + "/b.log");
  std::string distributed = slurp(d + "/sink.txt");
  // The same graph in one process, with the crossing connections delayed.
  auto t = tmpdir("split_twin");
  auto one = pelorus("run " + split_args(t) + " --set vars.delay=true --record " + t + "/one.mcap");
  ASSERT_EQ(one.code, 0) << one.out;
  EXPECT_EQ(distributed, slurp(t + "/sink.txt"));
  EXPECT_FALSE(distributed.empty());
  // Message by message, with times: the relay's output recorded by process b.
  auto e1 = pelorus("export " + d + "/b.mcap --topic /relay/out --format csv");
  auto e2 = pelorus("export " + t + "/one.mcap --topic /relay/out --format csv");
  ASSERT_EQ(e1.code, 0) << e1.out;
  EXPECT_EQ(e1.out, e2.out);
  EXPECT_GT(std::count(e1.out.begin(), e1.out.end(), '\n'), 90);
}

TEST(FrameworkDistributed, StopRequestInOneProcessEndsBoth) {
  auto d = tmpdir("split_stop");
  // Both parts get the same graph (a different --set would be refused as another graph).
  const std::string stop = " --set source.stop_after=25";
  pid_t b = spawn("run " + split_args(d) + stop + " --process b --no-record", d + "/b.log");
  auto a = pelorus("run " + split_args(d) + stop + " --process a --no-record");
  int rb = wait_exit(b);
  ASSERT_EQ(a.code, 0) << a.out;
  ASSERT_EQ(rb, 0) << slurp(d + "/b.log");
  EXPECT_NE(slurp(d + "/b.log").find("process 'a' stopped"), std::string::npos)
      << slurp(d + "/b.log");
  const long count = read_sink(d + "/sink.txt").count;
  EXPECT_EQ(count, 24);  // the 25th message would reach b only at the next tick
}

TEST(FrameworkDistributed, PartsRunningDifferentGraphsAreRefused) {
  auto d = tmpdir("split_mismatch");
  pid_t b =
      spawn("run " + split_args(d) + " --process b --no-record --peer-timeout 5 --set relay.add=1",
            d + "/b.log");
  auto a = pelorus("run " + split_args(d) + " --process a --no-record --peer-timeout 5");
  int rb = wait_exit(b);
  EXPECT_EQ(a.code, 4) << a.out;
  EXPECT_EQ(rb, 4) << slurp(d + "/b.log");
  // Whichever part hears the other first refuses; the other may only see it vanish.
  std::string both = a.out + slurp(d + "/b.log");
  EXPECT_NE(both.find("runs a different graph"), std::string::npos) << both;
}

TEST(FrameworkDistributed, MissingPeerIsReportedByName) {
  auto d = tmpdir("split_alone");
  auto r = pelorus("run " + split_args(d) + " --process b --no-record --peer-timeout 1");
  EXPECT_EQ(r.code, 4) << r.out;
  EXPECT_NE(r.out.find("no complete connection to a"), std::string::npos) << r.out;
}

TEST(FrameworkDistributed, UnknownProcessAndMissingTransportAreConfigErrors) {
  auto d = tmpdir("split_bad");
  auto r = pelorus("run " + split_args(d) + " --process c --no-record");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("unknown process 'c' (processes: a, b)"), std::string::npos) << r.out;
  std::string f = write(d, "notransport.yaml",
                        "processes: [a, b]\nnodes:\n"
                        "  s: {plugin: org.pelorus.test.counter, rate_hz: 1, process: a}\n"
                        "  k: {plugin: org.pelorus.test.sink, process: b}\n"
                        "connections:\n  - {from: s.out, to: k.in}\n");
  r = pelorus("validate " + f);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find(f + ":6:5: connection s.out -> k.in crosses processes 'a' -> 'b'"),
            std::string::npos)
      << r.out;
  f = write(d, "badproc.yaml",
            "processes: [a]\nnodes:\n  s: {plugin: org.pelorus.test.counter, rate_hz: 1, "
            "process: x}\n");
  r = pelorus("validate " + f);
  EXPECT_NE(r.out.find(f + ":3:62: node 's': unknown process 'x' (processes: a)"),
            std::string::npos)
      << r.out;
  f = write(d, "badqos.yaml",
            "processes: [a, b]\ntransport: {plugin: org.pelorus.test.spool_transport, params: "
            "{dir: x}}\nnodes:\n"
            "  s: {plugin: org.pelorus.test.counter, rate_hz: 1, process: a}\n"
            "  k: {plugin: org.pelorus.test.sink, process: b}\n"
            "connections:\n  - {from: s.out, to: k.in, qos: {reliability: sometimes, depth: 3}}\n");
  r = pelorus("validate " + f);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("reliability must be 'reliable' or 'best_effort', not 'sometimes'"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("unknown key 'depth' in 'qos'"), std::string::npos) << r.out;
  f = write(d, "nottransport.yaml",
            "processes: [a]\ntransport: {plugin: org.pelorus.test.counter}\nnodes:\n"
            "  s: {plugin: org.pelorus.test.counter, rate_hz: 1}\n");
  r = pelorus("validate " + f);
  EXPECT_NE(r.out.find("is not a transport"), std::string::npos) << r.out;
}

TEST(FrameworkDistributed, LostPublisherOnWallClockIsReportedAndRecorded) {
  auto d = tmpdir("split_wall");
  // b outlives a by two seconds: it must notice the loss, keep running and record it.
  pid_t b = spawn(
      "run " + split_args(d) + " --process b --clock wall --duration 3 --record " + d + "/b.mcap",
      d + "/b.log");
  auto a = pelorus("run " + split_args(d) + " --process a --clock wall --duration 1 --no-record");
  int rb = wait_exit(b);
  ASSERT_EQ(a.code, 0) << a.out;
  ASSERT_EQ(rb, 0) << slurp(d + "/b.log");
  std::string log = slurp(d + "/b.log");
  EXPECT_NE(log.find("link source.out -> relay.in lost"), std::string::npos) << log;
  auto links = pelorus("export " + d + "/b.mcap --list");
  EXPECT_NE(links.out.find("/_pelorus/links"), std::string::npos) << links.out;
}

// ---- open-loop replay (`play:`)

TEST(FrameworkPlay, RecordedTopicIsPlayedAtItsRecordedTimes) {
  auto d = tmpdir("play");
  auto r = pelorus("run " + kConfigs + "/pipeline.yaml --set vars.out=" + d +
                   "/sink.txt --record " + d + "/orig.mcap");
  ASSERT_EQ(r.code, 0) << r.out;
  std::string cfg = write(d, "play.yaml",
                          "play:\n  file: orig.mcap\n  topics:\n"
                          "    - {topic: /relay/out, to: sink.in}\n"
                          "    - {topic: /source/tracks, to: sink.tracks}\n"
                          "nodes:\n  sink: {plugin: org.pelorus.test.sink, params: {out_file: "
                          "played.txt}}\n");
  r = pelorus("run " + cfg + " --no-record");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("end of the played recording"), std::string::npos) << r.out;
  // The sink saw exactly what it saw in the recorded run.
  EXPECT_EQ(slurp(d + "/played.txt"), slurp(d + "/sink.txt"));
}

TEST(FrameworkPlay, MissingTopicWrongTypeAndBadFileAreNamed) {
  auto d = tmpdir("play_bad");
  auto r = pelorus("run " + kConfigs + "/pipeline.yaml --set vars.out=" + d +
                   "/sink.txt --record " + d + "/orig.mcap --duration 1");
  ASSERT_EQ(r.code, 0) << r.out;
  auto cfg = [&](const std::string& file, const std::string& topic, const std::string& to) {
    return write(d, "p.yaml",
                 "play:\n  file: " + file + "\n  topics:\n    - {topic: " + topic + ", to: " + to +
                     "}\nnodes:\n  sink: {plugin: org.pelorus.test.sink}\n");
  };
  r = pelorus("run " + cfg("orig.mcap", "/nope/out", "sink.in") + " --no-record");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("play: no topic /nope/out in " + d + "/orig.mcap (it has: /source/out"),
            std::string::npos)
      << r.out;
  r = pelorus("run " + cfg("orig.mcap", "/source/tracks", "sink.in") + " --no-record");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("is pelorus.msg.Tracks/1, but sink.in expects pelorus.msg.NavState/1"),
            std::string::npos)
      << r.out;
  write(d, "junk.mcap", "this is not an mcap file");
  r = pelorus("run " + cfg("junk.mcap", "/source/out", "sink.in") + " --no-record");
  EXPECT_EQ(r.code, 4) << r.out;
  EXPECT_NE(r.out.find("junk.mcap"), std::string::npos) << r.out;
  r = pelorus("validate " + cfg("orig.mcap", "/source/out", "sink.nope"));
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("'nope' is not an input of node 'sink'"), std::string::npos) << r.out;
}

TEST(FrameworkDistributed, FailingPartEndsItsPeersPromptlyWithTheReason) {
  auto d = tmpdir("split_fail");
  // Both parts validate the same graph, so the failure comes from a node's configure().
  std::string f = write(d, "fail.yaml",
                        "name: fw-fail\nclock: {mode: sim, duration_s: 5}\nprocesses: [a, b]\n"
                        "transport: {plugin: org.pelorus.test.spool_transport, params: {dir: " +
                            d +
                            "/spool}}\nnodes:\n"
                            "  s: {plugin: org.pelorus.test.counter, rate_hz: 10, process: a}\n"
                            "  k: {plugin: org.pelorus.test.sink, process: b}\n"
                            "  f: {plugin: org.pelorus.test.faulty, process: b, rate_hz: 1, "
                            "params: {mode: configure}}\n"
                            "connections:\n  - {from: s.out, to: k.in}\n");
  pid_t b = spawn("run " + f + " --process b --no-record --peer-timeout 30", d + "/b.log");
  auto a = pelorus("run " + f + " --process a --no-record --peer-timeout 30");
  int rb = wait_exit(b);
  EXPECT_EQ(rb, 2) << slurp(d + "/b.log");
  EXPECT_EQ(a.code, 4) << a.out;
  // Depending on timing a hears it during the start-up handshake or at the first tick.
  EXPECT_NE(a.out.find("process 'b' ended"), std::string::npos) << a.out;
  EXPECT_NE(a.out.find("its nodes failed to configure"), std::string::npos) << a.out;
}

TEST(FrameworkDistributed, PartsWithAnotherSeedOrAnEmptyProcessAreRefused) {
  auto d = tmpdir("split_seed");
  pid_t b = spawn("run " + split_args(d) + " --process b --no-record --peer-timeout 5 --seed 9",
                  d + "/b.log");
  auto a = pelorus("run " + split_args(d) + " --process a --no-record --peer-timeout 5");
  wait_exit(b);
  EXPECT_EQ(a.code, 4) << a.out;
  std::string both = a.out + slurp(d + "/b.log");
  EXPECT_NE(both.find("runs a different graph"), std::string::npos) << both;
  std::string f = write(d, "empty.yaml",
                        "processes: [a, b]\ntransport: {plugin: org.pelorus.test.spool_transport, "
                        "params: {dir: x}}\nnodes:\n"
                        "  s: {plugin: org.pelorus.test.counter, rate_hz: 1, process: a}\n"
                        "  k: {plugin: org.pelorus.test.sink, process: b, enabled: false}\n");
  auto r = pelorus("run " + f + " --process b --no-record");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("process 'b' has no nodes in this graph"), std::string::npos) << r.out;
}

TEST(FrameworkDistributed, GarbageOnTheClockTopicIsIgnored) {
  auto d = tmpdir("split_garbage");
  fs::create_directories(d + "/spool");
  // The spool transport names files after the hex of "topic|type"; add a writer of junk.
  std::string key = "pelorus/framework_test_split/_clock|pelorus.Clock/1", hex;
  for (unsigned char c : key) {
    const char* digits = "0123456789abcdef";
    hex += digits[c >> 4];
    hex += digits[c & 15];
  }
  {
    std::ofstream junk(d + "/spool/" + hex + ".w1_0", std::ios::binary);
    const uint32_t sizes[] = {3, 60};
    junk.write(reinterpret_cast<const char*>(&sizes[0]), 4);
    junk.write("abc", 3);
    std::string big(60, '\xff');
    std::memcpy(big.data(), "PELC", 4);  // wrong magic byte order, then garbage
    junk.write(reinterpret_cast<const char*>(&sizes[1]), 4);
    junk.write(big.data(), 60);
  }
  pid_t b = spawn("run " + split_args(d) + " --process b --no-record", d + "/b.log");
  auto a = pelorus("run " + split_args(d) + " --process a --no-record");
  EXPECT_EQ(wait_exit(b), 0) << slurp(d + "/b.log");
  EXPECT_EQ(a.code, 0) << a.out;
}

TEST(FrameworkPlay, RecordingOverThePlayedFileIsRefused) {
  auto d = tmpdir("play_self");
  auto r = pelorus("run " + kConfigs + "/pipeline.yaml --set vars.out=" + d +
                   "/sink.txt --record " + d + "/orig.mcap --duration 1");
  ASSERT_EQ(r.code, 0) << r.out;
  auto size = fs::file_size(d + "/orig.mcap");
  std::string cfg = write(d, "play.yaml",
                          "play:\n  file: orig.mcap\n  topics:\n    - {topic: /relay/out, to: "
                          "sink.in}\nnodes:\n  sink: {plugin: org.pelorus.test.sink}\n");
  r = pelorus("run " + cfg + " --record " + d + "/orig.mcap");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("is the played recording"), std::string::npos) << r.out;
  EXPECT_EQ(fs::file_size(d + "/orig.mcap"), size);
}
