// Hostile but fair input and faults, through the `pelorus` binary: every case
// here crashed, hung or lost data silently before. Each asserts the documented
// exit code and that the message names the file, field or byte.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#include <zlib.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "mcap.hpp"
#include "process.hpp"

namespace fs = std::filesystem;
using pelorus_test::bin;
using pelorus_test::has;
using pelorus_test::Result;
using pelorus_test::slurp;

namespace {

const std::string kTestPlugins = std::string(PELORUS_BINARY_DIR) + "/test-plugins";

Result sh(const std::string& cmd) {
  return pelorus_test::run(cmd);
}

std::string tmpdir(const std::string& name) {
  return pelorus_test::scratch_dir("pelorus_hard", name);
}

std::string write(const std::string& dir, const std::string& name, const std::string& text) {
  return pelorus_test::write_file(dir, name, text);
}

Result host_cmd(const std::string& args) {
  return sh("PELORUS_PLUGIN_PATH=" + kTestPlugins + " " + bin() + " " + args);
}

// A short run with one recorded topic that has span items.
const char* kRun = R"(nodes:
  source: {plugin: org.pelorus.test.counter, rate_hz: 10, params: {stop_after: 50, tracks: 3}}
  sink: {plugin: org.pelorus.test.sink, trigger: in}
connections:
  - {from: source.out, to: sink.in}
)";

std::string record_run(const std::string& d) {
  auto g = write(d, "run.yaml", kRun);
  auto r = host_cmd("run " + g + " --record " + d + "/r.mcap");
  EXPECT_EQ(r.code, 0) << r.out;
  return d + "/r.mcap";
}

}  // namespace

// ---- 1. crashes ---------------------------------------------------------------------

TEST(HardenCrash, NonScalarKeysUnderVarsAndClockAreRefused) {
  auto d = tmpdir("keys");
  for (const char* text : {"vars: {? [a, b] : 1}\nnodes: {}\n", "clock: {? {x: 1} : 1}\n",
                           "nodes:\n  ? [a]\n  : {plugin: x}\n"}) {
    auto g = write(d, "g.yaml", text);
    auto r = host_cmd("validate " + g);
    EXPECT_EQ(r.code, 2) << text << r.out;
    EXPECT_TRUE(has(r, g + ":")) << r.out;
    EXPECT_TRUE(has(r, "a mapping key must be a plain value")) << r.out;
  }
}

TEST(HardenCrash, ConfigOrIncludeThatIsADirectoryIsRefused) {
  auto d = tmpdir("dir");
  fs::create_directories(d + "/sub.yaml");
  auto r = host_cmd("validate " + d + "/sub.yaml");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_TRUE(has(r, "is a directory")) << r.out;
  auto g = write(d, "g.yaml", "include: [sub.yaml]\nnodes: {}\n");
  r = host_cmd("validate " + g);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_TRUE(has(r, d + "/sub.yaml: is a directory")) << r.out;
}

TEST(HardenCrash, PathComponentLongerThan255IsAnErrorNotAnAbort) {
  auto d = tmpdir("long");
  std::string longname(300, 'a');
  auto r = host_cmd("validate " + d + "/" + longname + ".yaml");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_TRUE(has(r, "not found")) << r.out;
  auto g = write(d, "g.yaml", "include: [" + longname + ".yaml]\nnodes: {}\n");
  r = host_cmd("validate " + g);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_TRUE(has(r, g + ":1:11")) << r.out;
  // A long variable is just a value (the guess "is it a file?" must not throw).
  g = write(d, "v.yaml", std::string(kRun) + "vars: {x: " + longname + "/" + longname + "}\n");
  r = host_cmd("validate " + g);
  EXPECT_EQ(r.code, 0) << r.out;
  r = host_cmd("run " + g + " --record " + d + "/" + longname + "/x.mcap");
  EXPECT_EQ(r.code, 4) << r.out;
  EXPECT_TRUE(has(r, "File name too long")) << r.out;
}

TEST(HardenCrash, ExportSurvivesUndefinedChannelAndSchemaIds) {
  auto d = tmpdir("ids");
  {
    pelorus::host::McapWriter w;
    std::string err;
    ASSERT_TRUE(w.open(d + "/bad.mcap", &err)) << err;
    uint16_t ch = w.add_channel(77, "/x/out", "pelorus-c", {});  // schema 77 never defined
    uint8_t payload[8] = {};
    w.write_message(ch, 0, 1, 1, payload, sizeof payload);
    w.write_message(9, 0, 2, 2, payload, sizeof payload);  // channel 9 never defined
    ASSERT_TRUE(w.close()) << w.error();
  }
  auto r = sh(bin() + " export " + d + "/bad.mcap --topic /x/out");
  EXPECT_TRUE(r.code == 0 || r.code == 1) << r.code << r.out;
  EXPECT_TRUE(has(r, "names schema 77, which no Schema record defines")) << r.out;
  EXPECT_TRUE(has(r, "names channel 9, which no Channel record defines")) << r.out;
  r = sh(bin() + " export " + d + "/bad.mcap --list");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(has(r, "1 messages name a channel that no Channel record defines")) << r.out;
}

// ---- 2. hangs -------------------------------------------------------------------------

TEST(HardenHang, NestedAliasesAreBoundedWithAClearError) {
  auto d = tmpdir("alias");
  std::string y = "vars:\n  a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i <= 7; ++i) {
    y += "  a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int k = 0; k < 10; ++k) y += std::string(k ? ", " : "") + "*a" + std::to_string(i - 1);
    y += "]\n";
  }
  auto g = write(d, "g.yaml", y);
  auto r = host_cmd("validate " + g);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_TRUE(has(r, "expands to more than")) << r.out;
  EXPECT_TRUE(has(r, g + ":")) << r.out;
}

TEST(HardenHang, IncludeFanOutIsBounded) {
  auto d = tmpdir("fanout");
  for (int i = 0; i < 30; ++i)
    write(d, "f" + std::to_string(i) + ".yaml",
          "include: [f" + std::to_string(i + 1) + ".yaml, f" + std::to_string(i + 1) + ".yaml]\n");
  write(d, "f30.yaml", "vars: {x: 1}\n");
  auto r = host_cmd("validate " + d + "/f0.yaml");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_TRUE(has(r, "files read through 'include'")) << r.out;
}

TEST(HardenHang, RatesAndDurationsThatWouldOverflowAreRefused) {
  auto d = tmpdir("rate");
  auto g = write(d, "g.yaml", "nodes:\n  s: {plugin: org.pelorus.test.counter, rate_hz: 1e-12}\n");
  auto r = host_cmd("validate " + g);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_TRUE(has(r, g + ":2:50: rate_hz must be a number in")) << r.out;
  g = write(d, "ok.yaml", kRun);
  r = host_cmd("run " + g + " --no-record --duration 1e10");
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_TRUE(has(r, "--duration expects a number in")) << r.out;
  r = host_cmd("validate " + g + " --set clock.duration_s=1e12");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_TRUE(has(r, "clock.duration_s = 1e+12 s is out of range")) << r.out;
  r = host_cmd("run " + g + " --no-record --realtime-factor 1e-300");
  EXPECT_EQ(r.code, 1) << r.out;
}

TEST(HardenHang, SecondSigintEndsAHungStepNamingTheNode) {
  auto d = tmpdir("hang");
  auto g = write(d, "g.yaml",
                 "nodes:\n  stuck: {plugin: org.pelorus.test.faulty, rate_hz: 10, params: "
                 "{mode: hang, marker: " +
                     d + "/hanging}}\n");
  pid_t pid = pelorus_test::spawn("PELORUS_PLUGIN_PATH=" + kTestPlugins + " exec " + bin() +
                                  " run " + g + " --record " + d + "/r.mcap > " + d + "/log 2>&1");
  while (!fs::exists(d + "/hanging")) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  kill(pid, SIGINT);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  kill(pid, SIGINT);
  EXPECT_EQ(pelorus_test::wait_exit(pid), 130);
  std::string log = slurp(d + "/log");
  EXPECT_NE(log.find("node 'stuck' was in step()"), std::string::npos) << log;
  // The recording was not closed: listed as incomplete, not refused.
  auto r = sh(bin() + " export " + d + "/r.mcap --list");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(has(r, "incomplete:")) << r.out;
}

// ---- 3. silent data loss --------------------------------------------------------------

TEST(HardenDataLoss, RecordingOntoAFullDeviceFailsWithTheErrno) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  auto d = tmpdir("full");
  auto g = write(d, "g.yaml", kRun);
  auto r = host_cmd("run " + g + " --record /dev/full");
  EXPECT_EQ(r.code, 4) << r.out;
  EXPECT_TRUE(has(r, "No space left on device")) << r.out;
  EXPECT_FALSE(has(r, "recording: /dev/full\n")) << r.out;
}

// The folder of the recording cannot be made: the error is that folder's own errno (here a
// file in the way: ENOTDIR; a read-only file system gives EROFS the same way), not the
// ENOENT that opening the file would report.
TEST(HardenDataLoss, RecordFolderThatCannotBeMadeReportsItsOwnErrno) {
  auto d = tmpdir("recdir");
  auto g = write(d, "g.yaml", kRun);
  write(d, "blocker", "not a folder\n");
  auto r = host_cmd("run " + g + " --record " + d + "/blocker/sub/x.mcap");
  EXPECT_EQ(r.code, 4) << r.out;
  EXPECT_TRUE(has(r, "cannot create the folder of the recording")) << r.out;
  EXPECT_TRUE(has(r, "Not a directory")) << r.out;
  EXPECT_FALSE(has(r, "No such file or directory")) << r.out;
}

TEST(HardenDataLoss, ExportToAMissingFolderOrFullDeviceFails) {
  auto d = tmpdir("exportout");
  auto rec = record_run(d);
  auto r = sh(bin() + " export " + rec + " --topic /source/out --out " + d + "/no/such/x.csv");
  EXPECT_EQ(r.code, 4) << r.out;
  EXPECT_TRUE(has(r, d + "/no/such/x.csv")) << r.out;
  EXPECT_TRUE(has(r, "No such file or directory")) << r.out;
  if (fs::exists("/dev/full")) {
    r = sh(bin() + " export " + rec + " --topic /source/out --out /dev/full");
    EXPECT_EQ(r.code, 4) << r.out;
    EXPECT_TRUE(has(r, "No space left on device")) << r.out;
  }
}

TEST(HardenDataLoss, FlippedBitIsCaughtByTheDataCrc) {
  auto d = tmpdir("crc");
  auto rec = record_run(d);
  auto ok = sh(bin() + " export " + rec + " --list");
  EXPECT_EQ(ok.code, 0) << ok.out;
  EXPECT_TRUE(has(ok, "complete, data CRC verified")) << ok.out;
  std::string bytes = slurp(rec);
  // A bit in the middle of the data section (inside a compressed chunk).
  bytes[bytes.size() / 2] ^= 0x10;
  write(d, "flipped.mcap", bytes);
  auto r = sh(bin() + " export " + d + "/flipped.mcap --topic /source/out");
  EXPECT_EQ(r.code, 4) << r.out;
  EXPECT_TRUE(has(r, "data section CRC mismatch")) << r.out;
  EXPECT_EQ(r.out.find("log_time_ns"), std::string::npos) << "nothing exported:\n" << r.out;
}

TEST(HardenDataLoss, RecordingWithoutFooterIsListedAndRecovered) {
  auto d = tmpdir("nofooter");
  auto rec = record_run(d);
  std::string bytes = slurp(rec);
  write(d, "cut.mcap", bytes.substr(0, bytes.size() * 2 / 3));  // a run killed mid-write
  auto l = sh(bin() + " export " + d + "/cut.mcap --list");
  EXPECT_EQ(l.code, 0) << l.out;
  EXPECT_TRUE(has(l, "/source/out")) << l.out;
  EXPECT_TRUE(has(l, "incomplete: truncated record at byte")) << l.out;
  auto strict = sh(bin() + " export " + d + "/cut.mcap --topic /source/out");
  EXPECT_EQ(strict.code, 4) << strict.out;
  EXPECT_TRUE(has(strict, "--recover")) << strict.out;
  auto rec2 =
      sh("{ " + bin() + " export " + d + "/cut.mcap --topic /source/out --recover 2>/dev/null; }");
  EXPECT_EQ(rec2.code, 0) << rec2.out;
  EXPECT_TRUE(has(rec2, "log_time_ns,")) << rec2.out;
  EXPECT_TRUE(has(rec2, "\n100000000,")) << rec2.out;
}

// ---- 4. corrupted results ---------------------------------------------------------------

TEST(HardenResults, ExportWarningsGoToStderrNotIntoTheData) {
  auto d = tmpdir("stderr");
  {
    pelorus::host::McapWriter w;
    std::string err;
    ASSERT_TRUE(w.open(d + "/m.mcap", &err)) << err;
    uint16_t s = w.add_schema("pelorus.msg.NavState/1", "pelorus-c", "");
    uint16_t ch = w.add_channel(s, "/x/nav", "pelorus-c", {});
    uint8_t shortmsg[8] = {};  // far smaller than a NavState: malformed
    w.write_message(ch, 0, 1, 1, shortmsg, sizeof shortmsg);
    ASSERT_TRUE(w.close());
  }
  auto out =
      sh("{ " + bin() + " export " + d + "/m.mcap --topic /x/nav --format jsonl 2>/dev/null; }");
  EXPECT_EQ(out.code, 0) << out.out;
  EXPECT_TRUE(out.out.empty()) << "stdout must hold only JSON lines:\n" << out.out;
  auto all = sh(bin() + " export " + d + "/m.mcap --topic /x/nav --format jsonl");
  EXPECT_TRUE(has(all, "skipped")) << all.out;
}

TEST(HardenResults, NonFiniteStateFailsTheRunNamingNodeAndTime) {
  auto d = tmpdir("nan");
  auto g = write(d, "g.yaml",
                 "nodes:\n  blowup: {plugin: org.pelorus.test.faulty, rate_hz: 10, on_error: "
                 "continue, params: {mode: nan}}\n");
  auto r = host_cmd("run " + g + " --no-record --duration 5");
  EXPECT_EQ(r.code, 4) << r.out;
  EXPECT_TRUE(has(r, "node 'blowup' published a non-finite position at t = 0.100 s")) << r.out;
}

// ---- 6. plugin loading --------------------------------------------------------------------

TEST(HardenPlugins, TruncatedOrGarbageLibraryIsRefusedNamingTheFile) {
  auto d = tmpdir("badso");
  std::string good = kTestPlugins + "/pelorus_test_nodes.so";
  ASSERT_TRUE(fs::exists(good)) << good;
  std::string bytes = slurp(good);
  write(d, "truncated.so", bytes.substr(0, bytes.size() / 2));
  write(d, "garbage.so", std::string(4096, '\x5a'));
  auto r = sh(bin() + " plugins --path " + d);
  EXPECT_EQ(r.code, 3) << r.out;
  EXPECT_TRUE(has(r, d + "/truncated.so: refused before loading:")) << r.out;
  EXPECT_TRUE(has(r, "(truncated)")) << r.out;
  EXPECT_TRUE(has(r, d + "/garbage.so: refused before loading: not an ELF file")) << r.out;
  // A run that needs other libraries still works, the bad ones first on the path.
  auto g = write(d, "g.yaml", kRun);
  r = sh("PELORUS_PLUGIN_PATH=" + d + ":" + kTestPlugins + " " + bin() + " run " + g +
         " --no-record");
  EXPECT_EQ(r.code, 0) << r.out;
}

TEST(HardenPlugins, RawAbiPluginMisusingPublishMeetsItsOnErrorPolicy) {
  // mode -> what the host must say; the plugin ignores every status it gets.
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"foreign_port", "publish on output index 1 but the plugin declares 1 outputs"},
      {"null_message", "null message pointer"},
      {"short_message", "struct_size 4 does not fit pelorus.msg.NavState"},
      {"borrowed_host", "publish through the host table of node 'first'"}};
  auto d = tmpdir("rogue");
  for (const auto& [mode, says] : cases) {
    for (const std::string policy : {"stop", "continue"}) {
      SCOPED_TRACE(mode + " under on_error: " + policy);
      const std::string counts = d + "/" + mode + "_" + policy + ".txt";
      // `first` is created first: its host table is the one `rogue` borrows.
      auto g = write(d, mode + "_" + policy + ".yaml",
                     "nodes:\n"
                     "  first: {plugin: org.pelorus.test.raw_rogue, rate_hz: 10, params: "
                     "{mode: good, stop_after: 1000}}\n"
                     "  rogue: {plugin: org.pelorus.test.raw_rogue, rate_hz: 10, on_error: " +
                         policy + ", params: {mode: " + mode +
                         ", stop_after: 20}}\n"
                         "  sink: {plugin: org.pelorus.test.sink, params: {out_file: " +
                         counts +
                         "}}\n"
                         "connections:\n  - {from: rogue.out, to: sink.in}\n");
      auto r = host_cmd("run " + g + " --no-record");
      EXPECT_TRUE(has(r, says)) << r.out;
      if (policy == "stop") {
        EXPECT_EQ(r.code, 4) << r.out;
        EXPECT_TRUE(has(r, "run ended at t = 0.000 s: node 'rogue' step failed: ")) << r.out;
      } else {
        // The run goes on: every valid message of the rogue arrives, nothing else.
        EXPECT_EQ(r.code, 0) << r.out;
        EXPECT_EQ(slurp(counts).substr(0, 6), "20 20 ") << r.out;
      }
    }
  }
}

// ---- 8. compressed input --------------------------------------------------------------------

// `copies` gzip members of 1 MiB of zeros each: tiny on disk, huge inflated.
std::string gzip_bomb(int copies) {
  std::string zeros(1 << 20, '\0'), member(1 << 16, '\0');
  z_stream zs{};
  EXPECT_EQ(deflateInit2(&zs, 9, Z_DEFLATED, 16 + MAX_WBITS, 9, Z_DEFAULT_STRATEGY), Z_OK);
  zs.next_in = reinterpret_cast<Bytef*>(zeros.data());
  zs.avail_in = uInt(zeros.size());
  zs.next_out = reinterpret_cast<Bytef*>(member.data());
  zs.avail_out = uInt(member.size());
  EXPECT_EQ(deflate(&zs, Z_FINISH), Z_STREAM_END);
  member.resize(zs.total_out);
  deflateEnd(&zs);
  std::string out;
  for (int i = 0; i < copies; ++i) out += member;
  return out;
}

TEST(HardenInput, GzipBombCaptureIsRefusedNamingTheFileAndTheLimit) {
  auto d = tmpdir("bomb");
  // 300 MiB inflated from ~300 KiB: beyond the 256 MiB floor of the bound.
  auto bomb = write(d, "bomb.pcap.gz", gzip_bomb(300));
  ASSERT_LT(fs::file_size(bomb), 1u << 20);
  auto r = host_cmd("radar-info " + bomb);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_TRUE(has(r, bomb + ": decompressed capture exceeds 268435456 bytes")) << r.out;
  // The same file played by a graph: a config error naming the parameter, file and limit.
  auto g = write(d, "g.yaml",
                 "nodes:\n  radar: {plugin: org.pelorus.radar_simrad.pcap_replay, params: {file: " +
                     bomb + "}}\n");
  r = host_cmd("run " + g + " --no-record");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_TRUE(has(r, "parameter 'file': " + bomb + ": decompressed capture exceeds 268435456"))
      << r.out;
}

TEST(HardenInput, OversizedCaptureIsRefusedBeforeItIsRead) {
  auto d = tmpdir("huge");
  // Sparse: 4 GiB + 1 byte that take no disk space; read, they would take 4 GiB of memory.
  const std::string huge = d + "/huge.pcap.gz";
  write(d, "huge.pcap.gz", "\x1f\x8b");
  std::error_code ec;
  fs::resize_file(huge, (uintmax_t(4) << 30) + 1, ec);
  if (ec) GTEST_SKIP() << "no sparse 4 GiB file here: " << ec.message();
  auto r = host_cmd("radar-info " + huge);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_TRUE(has(r, huge + ": 4294967297 bytes is more than the 4294967296 bytes")) << r.out;
  fs::remove(huge);
}

// ---- 7. minor -------------------------------------------------------------------------

TEST(HardenMinor, ValidateRefusesAMissingRequiredInputFile) {
  auto d = tmpdir("missing");
  auto g = write(d, "g.yaml",
                 "nodes:\n  radar: {plugin: org.pelorus.radar_simrad.pcap_replay, params: {file: "
                 "no_such_capture.pcap}}\n");
  auto r = host_cmd("validate " + g);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_TRUE(has(r, g + ":2:")) << r.out;
  EXPECT_TRUE(has(r, "parameter 'file': '" + d + "/no_such_capture.pcap' not found")) << r.out;
}

TEST(HardenMinor, DuplicateKeysAreRefused) {
  auto d = tmpdir("dup");
  auto g = write(d, "g.yaml", "clock: {seed: 1}\nnodes: {}\nclock: {seed: 2}\n");
  auto r = host_cmd("validate " + g);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_TRUE(has(r, g + ":3:1: duplicate key 'clock' (first at 1:1)")) << r.out;
  g = write(d, "n.yaml", "nodes:\n  a: {plugin: org.pelorus.test.counter}\n  a: {rate_hz: 1}\n");
  r = host_cmd("validate " + g);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_TRUE(has(r, "duplicate key 'a'")) << r.out;
}

TEST(HardenMinor, TyposAndBadNumbersOnTheCommandLineAreRefused) {
  auto d = tmpdir("cli");
  auto g = write(d, "g.yaml", kRun);
  auto r = host_cmd("validate " + g + " --set clock.duration=5");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_TRUE(has(r, "unknown clock key 'duration'")) << r.out;
  r = host_cmd("run " + g + " --no-record --log-level bogus");
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_TRUE(has(r, "--log-level")) << r.out;
  for (const char* seed : {"1.7", "1e300"}) {
    r = host_cmd("run " + g + " --no-record --seed " + seed);
    EXPECT_EQ(r.code, 1) << seed << r.out;
    r = host_cmd("validate " + g + " --set clock.seed=" + seed);
    EXPECT_EQ(r.code, 2) << seed << r.out;
    EXPECT_TRUE(has(r, "clock.seed must be an integer")) << r.out;
  }
}
