// Recordings as other tools see them: every kind of recording the host writes is read
// by the official MCAP reader (@mcap/core + @mcap/nodejs, run by node: CRCs, summary,
// counts against the host's own, reading by time), and the Foxglove views are
// validated against @foxglove/schemas' JSON Schemas (ajv). The npm packages are
// vendored (tests/npm) and unpacked into the build tree: no network at test time.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "mcap.hpp"
#include "process.hpp"

namespace fs = std::filesystem;
using json = nlohmann::json;
using pelorus_test::bin;
using pelorus_test::has;
using pelorus_test::Result;
using pelorus_test::slurp;

namespace {

Result sh(const std::string& cmd) {
  return pelorus_test::run(cmd);
}

std::string tmpdir(const std::string& name) {
  return pelorus_test::scratch_dir("pelorus_viewers", name);
}

std::string write(const std::string& dir, const std::string& name, const std::string& text) {
  return pelorus_test::write_file(dir, name, text);
}

const std::string kConfigs = std::string(PELORUS_SOURCE_DIR) + "/configs";
const std::string kScripts = std::string(PELORUS_SOURCE_DIR) + "/tests/viewers";

// node with the vendored packages; a missing node is a failure, not a skip.
Result node(const std::string& script, const std::string& args) {
  if (sh("command -v node").code != 0) {
    ADD_FAILURE() << "node not found: scripts/setup-deps.sh installs Debian's nodejs";
    return {};
  }
  return sh("NODE_PATH=" + std::string(PELORUS_NPM_MODULES) + " node " + kScripts + "/" + script +
            " " + args + " 2>&1");
}

// The last JSON line a check script printed.
json last_json(const Result& r) {
  std::istringstream in(r.out);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty() && line[0] == '{') last = line;
  return json::parse(last, nullptr, false);
}

struct HostCounts {
  uint64_t messages = 0, channels = 0, schemas = 0, chunks = 0;
  bool found = false;
};

// "recorded N messages, C channels, S schemas, K chunks (...)" from the run's log.
HostCounts host_counts(const std::string& log) {
  HostCounts c;
  std::smatch m;
  static const std::regex re(
      R"(recorded (\d+) messages, (\d+) channels, (\d+) schemas, (\d+) chunks)");
  if (std::regex_search(log, m, re)) {
    c.found = true;
    c.messages = std::stoull(m[1]);
    c.channels = std::stoull(m[2]);
    c.schemas = std::stoull(m[3]);
    c.chunks = std::stoull(m[4]);
  }
  return c;
}

// Runs a config and checks its recording with the official reader against the host's counts.
json run_and_check(const std::string& args, const std::string& rec,
                   const std::string& compression) {
  auto r = sh(bin() + " run " + args + " --record " + rec);
  EXPECT_EQ(r.code, 0) << r.out;
  HostCounts host = host_counts(r.out);
  EXPECT_TRUE(host.found) << r.out;
  auto c = node("mcap_check.cjs", rec + " --expect-compression " + compression);
  EXPECT_EQ(c.code, 0) << c.out;
  json j = last_json(c);
  EXPECT_TRUE(j.is_object()) << c.out;
  if (!j.is_object()) return j;
  EXPECT_GT(host.messages, 0u);
  EXPECT_EQ(j["messages"].get<uint64_t>(), host.messages) << c.out;
  EXPECT_EQ(j["channels"].get<uint64_t>(), host.channels) << c.out;
  EXPECT_EQ(j["schemas"].get<uint64_t>(), host.schemas) << c.out;
  EXPECT_EQ(j["chunks"].get<uint64_t>(), host.chunks) << c.out;
  EXPECT_GT(j["window"]["messages"].get<uint64_t>(), 0u) << c.out;
  return j;
}

std::string overlay(const std::string& d, const std::string& name, const std::string& base,
                    const std::string& extra) {
  return write(d, name, "include: " + kConfigs + "/" + base + "\n" + extra);
}

}  // namespace

TEST(ViewersMcap, EveryKindOfRecordingOpensInTheOfficialReader) {
  auto d = tmpdir("kinds");
  // 1. The default graph (spoke radar -> IPDA -> SB-MPC), default compression (zstd).
  json def = run_and_check(kConfigs + "/default.yaml --duration 60", d + "/default.mcap", "zstd");
  ASSERT_TRUE(def.is_object());
  EXPECT_GT(def["topics"]["/tracker/tracks"].get<uint64_t>(), 0u) << def.dump();
  EXPECT_GE(def["metadata"].get<int>(), 1);  // pelorus.run, indexed
  // 2. Ground truth, lz4, small chunks (many chunks: seeking goes through the index).
  auto lz4 = overlay(d, "lz4.yaml", "ground-truth.yaml",
                     "record_compression: lz4\nrecord_chunk_kib: 16\n");
  json l = run_and_check(lz4 + " --duration 120", d + "/lz4.mcap", "lz4");
  ASSERT_TRUE(l.is_object());
  EXPECT_GT(l["chunks"].get<int>(), 3) << l.dump();
  // 3. Stored chunks (no compression).
  auto none = overlay(d, "none.yaml", "ground-truth.yaml", "record_compression: none\n");
  run_and_check(none + " --duration 30", d + "/none.mcap", "none");
  // 4. An open-loop replay (play:) of the first recording.
  run_and_check(kConfigs + "/replay-decision.yaml --set vars.recording=" + d + "/default.mcap",
                d + "/replay.mcap", "zstd");
  // 5. A run with the Foxglove views beside the raw channels.
  auto views = overlay(d, "views.yaml", "ground-truth.yaml", "record_views: true\n");
  run_and_check(views + " --duration 30", d + "/views.mcap", "zstd");
  // 6. The default graph split over two processes (DDS): each part writes its own recording.
  if (fs::exists(std::string(PELORUS_PLUGIN_DIR) + "/pelorus_dds.so")) {
    // A DDS domain of this test process's own, so that concurrent runs never meet.
    const std::string split = kConfigs + "/split.yaml --duration 30 --set transport.domain_id=" +
                              std::to_string(10 + int(getpid() % 200));
    pid_t control = pelorus_test::spawn(bin() + " run " + split + " --process control --record " +
                                        d + "/control.mcap > " + d + "/control.log 2>&1");
    run_and_check(split + " --process radar", d + "/radar.mcap", "zstd");
    ASSERT_EQ(pelorus_test::wait_exit(control), 0) << slurp(d + "/control.log");
    HostCounts host = host_counts(slurp(d + "/control.log"));
    auto c = node("mcap_check.cjs", d + "/control.mcap");
    EXPECT_EQ(c.code, 0) << c.out;
    json j = last_json(c);
    ASSERT_TRUE(j.is_object() && host.found) << c.out;
    EXPECT_EQ(j["messages"].get<uint64_t>(), host.messages) << c.out;
    EXPECT_EQ(j["channels"].get<uint64_t>(), host.channels) << c.out;
  }
  // 7. The Foxglove export of the first recording; the host's counts are those it prints.
  auto e = sh(bin() + " export " + d + "/default.mcap --to foxglove " + d + "/fox.mcap");
  ASSERT_EQ(e.code, 0) << e.out;
  std::smatch m;
  ASSERT_TRUE(
      std::regex_search(e.out, m, std::regex(R"(wrote (\d+) Foxglove messages on (\d+) channels)")))
      << e.out;
  auto c = node("mcap_check.cjs", d + "/fox.mcap --expect-compression zstd");
  EXPECT_EQ(c.code, 0) << c.out;
  json f = last_json(c);
  ASSERT_TRUE(f.is_object()) << c.out;
  EXPECT_EQ(f["messages"].get<uint64_t>(), std::stoull(m[1])) << c.out;
  EXPECT_EQ(f["channels"].get<uint64_t>(), std::stoull(m[2])) << c.out;
}

TEST(ViewersMcap, TheReaderCheckFindsDamage) {
  auto d = tmpdir("damage");
  auto g =
      overlay(d, "g.yaml", "ground-truth.yaml", "record_compression: none\nrecord_chunk_kib: 16\n");
  auto r = sh(bin() + " run " + g + " --duration 60 --record " + d + "/ok.mcap");
  ASSERT_EQ(r.code, 0) << r.out;
  ASSERT_EQ(node("mcap_check.cjs", d + "/ok.mcap").code, 0);
  const std::string bytes = slurp(d + "/ok.mcap");
  // A flipped bit in the middle of the data section: inside a stored chunk's messages.
  std::string flipped = bytes;
  flipped[flipped.size() / 2] ^= 0x04;
  write(d, "flipped.mcap", flipped);
  auto c = node("mcap_check.cjs", d + "/flipped.mcap");
  EXPECT_EQ(c.code, 1) << c.out;
  EXPECT_TRUE(has(c, "CRC")) << c.out;
  auto ours = sh(bin() + " export " + d + "/flipped.mcap --topic /sim/nav");
  EXPECT_EQ(ours.code, 4) << ours.out;
  EXPECT_TRUE(has(ours, "CRC mismatch")) << ours.out;
  // A flipped bit in the summary section: the Footer's CRC catches it.
  std::string summary = bytes;
  summary[summary.size() - 200] ^= 0x01;
  write(d, "summary.mcap", summary);
  EXPECT_EQ(node("mcap_check.cjs", d + "/summary.mcap").code, 1);
  auto s = sh(bin() + " export " + d + "/summary.mcap --topic /sim/nav");
  EXPECT_EQ(s.code, 4) << s.out;
  EXPECT_TRUE(has(s, "summary section CRC mismatch")) << s.out;
  // A run killed mid-write: no summary, no footer. The official reader refuses it;
  // `export --recover` still delivers every message of every complete chunk.
  write(d, "cut.mcap", bytes.substr(0, bytes.size() / 2));
  EXPECT_EQ(node("mcap_check.cjs", d + "/cut.mcap").code, 1);
  auto list = sh(bin() + " export " + d + "/cut.mcap --list");
  EXPECT_EQ(list.code, 0) << list.out;
  EXPECT_TRUE(has(list, "incomplete: truncated record at byte")) << list.out;
  // Only stdout (the data): sh() merges stderr, so discard it inside a group.
  auto full =
      sh("{ " + bin() + " export " + d + "/ok.mcap --topic /sim/nav --format jsonl 2>/dev/null; }");
  auto part = sh("{ " + bin() + " export " + d +
                 "/cut.mcap --topic /sim/nav --format jsonl --recover 2>/dev/null; }");
  EXPECT_EQ(part.code, 0) << part.out;
  auto lines = [](const std::string& text) { return std::count(text.begin(), text.end(), '\n'); };
  EXPECT_GT(lines(part.out), 10) << "complete chunks before the cut are recovered";
  EXPECT_LT(lines(part.out), lines(full.out));
  EXPECT_EQ(full.out.compare(0, part.out.size(), part.out), 0) << "a prefix of the full export";
}

TEST(ViewersMcap, SameSeedGivesByteIdenticalRecordingsWithViews) {
  auto d = tmpdir("det");
  for (const char* comp : {"lz4", "zstd"}) {
    auto g = overlay(d, std::string(comp) + ".yaml", "ground-truth.yaml",
                     std::string("record_views: true\nrecord_compression: ") + comp +
                         "\nrecord_chunk_kib: 32\n");
    ASSERT_EQ(sh(bin() + " run " + g + " --duration 60 --seed 3 --record " + d + "/a.mcap").code,
              0);
    ASSERT_EQ(sh(bin() + " run " + g + " --duration 60 --seed 3 --record " + d + "/b.mcap").code,
              0);
    const std::string a = slurp(d + "/a.mcap"), b = slurp(d + "/b.mcap");
    EXPECT_GT(a.size(), 1000u);
    EXPECT_TRUE(a == b) << comp << ": recordings of the same seed differ";
  }
}

TEST(ViewersMcap, RecordingOptionsAreValidatedNamingTheField) {
  auto d = tmpdir("opts");
  struct Case {
    std::string text, expect;
  } cases[] = {
      {"record_compression: gzip\n", "record_compression must be none, lz4 or zstd, not 'gzip'"},
      {"record_compression: [zstd]\n", "record_compression must be none, lz4 or zstd"},
      {"record_chunk_kib: 0\n", "record_chunk_kib must be an integer in [1, 65536], not '0'"},
      {"record_chunk_kib: 1.5\n", "record_chunk_kib must be an integer in [1, 65536]"},
      {"record_views: maybe\n", "record_views must be true or false, not 'maybe'"},
  };
  for (const auto& c : cases) {
    auto g = overlay(d, "g.yaml", "ground-truth.yaml", c.text);
    auto r = sh(bin() + " validate " + g);
    EXPECT_EQ(r.code, 2) << c.text << r.out;
    EXPECT_TRUE(has(r, g + ":2:")) << "names file:line:column\n" << r.out;
    EXPECT_TRUE(has(r, c.expect)) << r.out;
  }
  auto ok = overlay(d, "ok.yaml", "ground-truth.yaml",
                    "vars: {c: lz4}\nrecord_compression: ${c}\nrecord_views: true\n");
  EXPECT_EQ(sh(bin() + " validate " + ok).code, 0);
}

// Files of older hosts (unchunked, no summary) are still read.
TEST(ViewersMcap, ExportReadsUnchunkedRecordingsOfOlderHosts) {
  auto d = tmpdir("old");
  std::vector<uint8_t> b;
  auto u = [&](uint64_t v, int n) {
    for (int i = 0; i < n; ++i) b.push_back(uint8_t(v >> (8 * i)));
  };
  auto str = [&](const std::string& s) {
    u(s.size(), 4);
    b.insert(b.end(), s.begin(), s.end());
  };
  auto rec = [&](uint8_t op, const std::function<void()>& body) {
    b.push_back(op);
    size_t at = b.size();
    u(0, 8);
    size_t start = b.size();
    body();
    uint64_t len = b.size() - start;
    for (int i = 0; i < 8; ++i) b[at + i] = uint8_t(len >> (8 * i));
  };
  const uint8_t magic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};
  b.insert(b.end(), magic, magic + 8);
  rec(0x01, [&] {
    str("pelorus");
    str("pelorus-mcap");
  });
  rec(0x03, [&] {
    u(1, 2);
    str("pelorus.msg.NavState/1");
    str("pelorus-c");
    str("");
  });
  rec(0x04, [&] {
    u(0, 2);
    u(1, 2);
    str("/sim/nav");
    str("pelorus-c");
    u(0, 4);
  });
  for (int k = 0; k < 3; ++k)
    rec(0x05, [&] {
      u(0, 2);
      u(k, 4);
      u(uint64_t(k) * 100000000, 8);
      u(uint64_t(k) * 100000000, 8);
      std::vector<uint8_t> msg(136, 0);  // pel_nav_state_t: header + 2 u32 + 14 doubles
      const uint32_t size = 136;
      std::memcpy(msg.data(), &size, 4);
      const double north = 10.0 * k;
      std::memcpy(msg.data() + 24, &north, 8);
      b.insert(b.end(), msg.begin(), msg.end());
    });
  const uint32_t crc = pelorus::host::crc32_update(0, b.data(), b.size());
  rec(0x0F, [&] { u(crc, 4); });
  rec(0x02, [&] {
    u(0, 8);
    u(0, 8);
    u(0, 4);
  });
  b.insert(b.end(), magic, magic + 8);
  write(d, "old.mcap", std::string(b.begin(), b.end()));
  auto l = sh(bin() + " export " + d + "/old.mcap --list");
  EXPECT_EQ(l.code, 0) << l.out;
  EXPECT_TRUE(has(l, "/sim/nav  pelorus.msg.NavState/1  3 messages")) << l.out;
  EXPECT_TRUE(has(l, "complete, data CRC verified")) << l.out;
  auto e = sh("{ " + bin() + " export " + d + "/old.mcap --topic /sim/nav 2>/dev/null; }");
  EXPECT_EQ(e.code, 0) << e.out;
  EXPECT_TRUE(has(e, "\n200000000,")) << e.out;
}

// Hostile chunks are refused naming the chunk, never allocated or decoded blindly.
TEST(ViewersMcap, HostileChunksAreRefusedNamingTheByte) {
  auto d = tmpdir("hostile");
  auto file = [&](uint64_t usize, const std::string& comp, const std::string& payload) {
    std::string b("\x89MCAP0\r\n", 8);
    auto u = [&](uint64_t v, int n) {
      for (int i = 0; i < n; ++i) b.push_back(char(uint8_t(v >> (8 * i))));
    };
    b.push_back(0x01);  // Header
    u(8, 8);
    u(0, 4);
    u(0, 4);
    b.push_back(0x06);  // Chunk
    u(8 + 8 + 8 + 4 + 4 + comp.size() + 8 + payload.size(), 8);
    u(0, 8);
    u(0, 8);
    u(usize, 8);
    u(0, 4);
    u(comp.size(), 4);
    b += comp;
    u(payload.size(), 8);
    b += payload;
    return b;
  };
  write(d, "huge.mcap", file(uint64_t(1) << 40, "zstd", "garbage"));
  auto r = sh(bin() + " export " + d + "/huge.mcap --list");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(has(r, "chunk at byte 25 claims 1099511627776 uncompressed bytes")) << r.out;
  write(d, "garbage.mcap", file(64, "zstd", "not a zstd frame"));
  r = sh(bin() + " export " + d + "/garbage.mcap --list");
  EXPECT_TRUE(has(r, "chunk at byte 25")) << r.out;
  write(d, "lz4.mcap", file(64, "lz4", "not an lz4 frame"));
  r = sh(bin() + " export " + d + "/lz4.mcap --list");
  EXPECT_TRUE(has(r, "chunk at byte 25 cannot be decompressed: lz4")) << r.out;
  write(d, "brotli.mcap", file(4, "brotli", "abcd"));
  r = sh(bin() + " export " + d + "/brotli.mcap --list");
  EXPECT_TRUE(has(r, "unsupported compression 'brotli'")) << r.out;
}

TEST(ViewersFoxglove, ExportAndRecordedViewsValidateAgainstFoxgloveSchemas) {
  auto d = tmpdir("fox");
  // The default graph with the radar video recorded for the PPI view (views see every
  // output, also those record_exclude leaves out of the raw channels).
  auto g = overlay(d, "g.yaml", "default.yaml", "record_views: true\n");
  auto r = sh(bin() + " run " + g + " --duration 90 --record " + d + "/run.mcap");
  ASSERT_EQ(r.code, 0) << r.out;
  auto e = sh(bin() + " export " + d + "/run.mcap --to foxglove " + d + "/fox.mcap");
  ASSERT_EQ(e.code, 0) << e.out;
  for (const std::string& file : {d + "/run.mcap", d + "/fox.mcap"}) {
    auto c = node("foxglove_check.cjs", file);
    EXPECT_EQ(c.code, 0) << c.out;
    json j = last_json(c);
    ASSERT_TRUE(j.is_object()) << c.out;
    for (const char* t :
         {"/foxglove/tf", "/foxglove/own_ship", "/foxglove/vessels", "/foxglove/tracks",
          "/foxglove/obstacles", "/foxglove/path", "/foxglove/fix/own_ship",
          "/foxglove/fix/targets", "/foxglove/log", "/foxglove/decision"})
      EXPECT_GT(j["topics"].value(t, 0), 0) << file << ": " << t << "\n" << c.out;
    if (file == d + "/run.mcap") {
      EXPECT_GT(j["topics"].value("/foxglove/radar", 0), 0) << c.out;
    }
  }
}

// Every topic the layout in docs/foxglove refers to (a message path's topic part) is a
// view channel, and the layout has the 3D, Map, Plot and Log panels it promises.
TEST(ViewersFoxglove, TheLayoutRefersOnlyToViewChannels) {
  auto d = tmpdir("layout");
  auto g = overlay(d, "g.yaml", "ground-truth.yaml", "");
  ASSERT_EQ(sh(bin() + " run " + g + " --duration 10 --record " + d + "/run.mcap").code, 0);
  ASSERT_EQ(sh(bin() + " export " + d + "/run.mcap --to foxglove " + d + "/fox.mcap").code, 0);
  pelorus::host::McapReader r;
  std::string err;
  ASSERT_TRUE(r.open(d + "/fox.mcap", &err)) << err;
  ASSERT_TRUE(r.verify(&err)) << err;
  std::set<std::string> channels;
  for (const auto& [id, ch] : r.channels()) channels.insert(ch.topic);
  json layout =
      json::parse(slurp(std::string(PELORUS_SOURCE_DIR) + "/docs/foxglove/pelorus-layout.json"),
                  nullptr, false);
  ASSERT_TRUE(layout.is_object());
  std::set<std::string> used;
  std::function<void(const json&)> walk = [&](const json& j) {
    if (j.is_string()) {
      const std::string s = j.get<std::string>();
      if (s.rfind("/foxglove/", 0) == 0) used.insert(s.substr(0, s.find('.')));
      return;
    }
    if (!j.is_structured()) return;
    for (const auto& [k, v] : j.items()) {
      if (j.is_object() && k.rfind("/foxglove/", 0) == 0) used.insert(k);
      walk(v);
    }
  };
  walk(layout);
  EXPECT_GE(used.size(), 8u);
  for (const auto& t : used) EXPECT_TRUE(channels.count(t)) << t << " is not a view channel";
  std::set<std::string> panels;
  for (const auto& [id, cfg] : layout["configById"].items())
    panels.insert(id.substr(0, id.find('!')));
  for (const char* p : {"3D", "map", "Plot", "RosOut"}) EXPECT_TRUE(panels.count(p)) << p;
}

TEST(ViewersFoxglove, TheSchemaCheckFindsAnInvalidMessage) {
  auto d = tmpdir("badfox");
  auto g = overlay(d, "g.yaml", "ground-truth.yaml", "");
  ASSERT_EQ(sh(bin() + " run " + g + " --duration 20 --record " + d + "/run.mcap").code, 0);
  ASSERT_EQ(sh(bin() + " export " + d + "/run.mcap --to foxglove " + d + "/fox.mcap").code, 0);
  ASSERT_EQ(node("foxglove_check.cjs", d + "/fox.mcap").code, 0);
  // The same channels, one message without its required fields.
  pelorus::host::McapReader in;
  std::string err;
  ASSERT_TRUE(in.open(d + "/fox.mcap", &err)) << err;
  ASSERT_TRUE(in.verify(&err)) << err;
  pelorus::host::McapWriter w;
  ASSERT_TRUE(w.open(d + "/bad.mcap", &err)) << err;
  uint16_t scene = 0;
  for (const auto& [id, s] : in.schemas())
    if (s.name == "foxglove.SceneUpdate") {
      uint16_t sid = w.add_schema(s.name, s.encoding, s.data);
      scene = w.add_channel(sid, "/foxglove/tracks", "json", {});
    }
  const std::string bad = R"({"deletions": [], "entities": [{"id": "track/1"}]})";
  w.write_message(scene, 0, 1000, 1000, reinterpret_cast<const uint8_t*>(bad.data()), bad.size());
  ASSERT_TRUE(w.close()) << w.error();
  auto c = node("foxglove_check.cjs", d + "/bad.mcap");
  EXPECT_EQ(c.code, 1) << c.out;
  EXPECT_TRUE(has(c, "is not a valid foxglove.SceneUpdate")) << c.out;
}

TEST(ViewersFoxglove, ExportRefusesBadOptionsAndDamagedInput) {
  auto d = tmpdir("foxopts");
  auto g = overlay(d, "g.yaml", "ground-truth.yaml", "");
  ASSERT_EQ(sh(bin() + " run " + g + " --duration 10 --record " + d + "/run.mcap").code, 0);
  auto r = sh(bin() + " export " + d + "/run.mcap --to foxglove " + d + "/x.mcap --origin 95,10");
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_TRUE(has(r, "--origin must be LAT,LON")) << r.out;
  r = sh(bin() + " export " + d + "/run.mcap --to foxglove " + d + "/x.mcap --compression gz");
  EXPECT_EQ(r.code, 1) << r.out;
  r = sh(bin() + " export " + d + "/run.mcap --to rviz " + d + "/x.mcap");
  EXPECT_EQ(r.code, 1) << r.out;
  std::string bytes = slurp(d + "/run.mcap");
  write(d, "cut.mcap", bytes.substr(0, bytes.size() / 2));
  r = sh(bin() + " export " + d + "/cut.mcap --to foxglove " + d + "/x.mcap");
  EXPECT_EQ(r.code, 4) << r.out;
  EXPECT_TRUE(has(r, "--recover")) << r.out;
  r = sh(bin() + " export " + d + "/run.mcap --to foxglove " + d + "/no/such/x.mcap");
  EXPECT_EQ(r.code, 4) << r.out;
  EXPECT_TRUE(has(r, "No such file or directory")) << r.out;
}

// Live: `--foxglove-ws` serves the views to clients of the Foxglove WebSocket protocol
// (@foxglove/ws-protocol's client); a client that stops reading loses messages, the run
// loses nothing.
TEST(ViewersLive, ClientsReceiveEveryChannelAndASlowClientDoesNotHoldTheRun) {
  auto d = tmpdir("live");
  // Paced (50x real time) so that clients connect while it runs; port 0: a free port.
  pid_t run = pelorus_test::spawn(bin() + " run " + kConfigs +
                                  "/ground-truth.yaml --duration 300 --realtime-factor 50 "
                                  "--no-record --foxglove-ws 127.0.0.1:0 > " +
                                  d + "/run.log 2>&1");
  std::string port;
  static const std::regex re(R"(serving the views on port (\d+))");
  for (int i = 0; i < 400 && port.empty(); ++i) {  // up to 40 s for the graph to load
    std::smatch m;
    const std::string log = slurp(d + "/run.log");
    if (std::regex_search(log, m, re))
      port = m[1];
    else
      usleep(100000);
  }
  ASSERT_FALSE(port.empty()) << slurp(d + "/run.log");
  // exec: the pid is node's, ended below once the run is over.
  pid_t slow = pelorus_test::spawn("NODE_PATH=" + std::string(PELORUS_NPM_MODULES) + " exec node " +
                                   kScripts + "/ws_check.cjs " + port + " --slow --timeout 30 > " +
                                   d + "/slow.out 2>&1");
  auto fast =
      node("ws_check.cjs", port +
                               " --want /foxglove/tf,/foxglove/own_ship,/foxglove/vessels,"
                               "/foxglove/obstacles,/foxglove/path,/foxglove/fix/own_ship,"
                               "/foxglove/fix/targets,/foxglove/decision --min 5 --timeout 30");
  EXPECT_EQ(fast.code, 0) << fast.out;
  json j = last_json(fast);
  ASSERT_TRUE(j.is_object()) << fast.out;
  EXPECT_EQ(j["advertised"].get<int>(), 11) << fast.out;
  EXPECT_GT(j["time_messages"].get<int>(), 0) << fast.out;
  ASSERT_EQ(pelorus_test::wait_exit(run), 0) << slurp(d + "/run.log");
  kill(slow, SIGTERM);
  pelorus_test::wait_exit(slow);
  const std::string log = slurp(d + "/run.log");
  EXPECT_NE(log.find("duration reached"), std::string::npos) << log;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      log, m, std::regex(R"(foxglove-ws: (\d+) clients, (\d+) messages sent, (\d+) dropped)")))
      << log;
  EXPECT_EQ(m[1], "2") << log;
  EXPECT_GT(std::stoull(m[3]), 0u) << "the slow client's queue overflowed (drop-oldest)\n" << log;
  auto bad = sh(bin() + " run " + kConfigs + "/ground-truth.yaml --duration 1 --no-record " +
                "--foxglove-ws 127.0.0.1:99999");
  EXPECT_EQ(bad.code, 1) << bad.out;
  EXPECT_TRUE(has(bad, "is not [HOST:]PORT")) << bad.out;
}
