// The SDK's typed recording reader (pelorus/sdk/recording.hpp) on recordings the
// host writes: values read back as the C structs the plugins published, channels
// chosen by schema or by topic, and damage reported with the file and byte.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <pelorus/sdk/recording.hpp>
#include <string>
#include <vector>

#include "process.hpp"

namespace {

namespace fs = std::filesystem;
using pelorus::MessageInfo;
using pelorus::RecordingError;
using pelorus::RecordingReader;

// tests/framework/configs/pipeline.yaml: source (counter) publishes NavState
// (north_m = step count) on /source/out and 3 tracks (id i+1, state[0] = step + i)
// on /source/tracks; relay adds 100 to north_m on /relay/out.
const fs::path& recording() {
  static const fs::path file = [] {
    fs::path dir = fs::temp_directory_path() / ("recording_reader_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const fs::path rec = dir / "pipeline.mcap";
    int code = -1;
    const std::string out = pelorus_test::sh(
        pelorus_test::bin() + " run " + PELORUS_SOURCE_DIR +
            "/tests/framework/configs/pipeline.yaml --plugin-path " + PELORUS_TEST_PLUGIN_DIR +
            " --set vars.out=" + (dir / "sink.txt").string() + " --duration 3 --record " +
            rec.string() + " --log-level warn",
        &code);
    EXPECT_EQ(code, 0) << out;
    return rec;
  }();
  return file;
}

std::vector<char> bytes_of(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), {}};
}

fs::path write_copy(const std::vector<char>& b, const std::string& name) {
  const fs::path p = recording().parent_path() / name;
  std::ofstream(p, std::ios::binary).write(b.data(), std::streamsize(b.size()));
  return p;
}

TEST(RecordingReader, ReadsBackWhatThePluginsPublished) {
  RecordingReader rec(recording().string());
  std::vector<uint32_t> scans;
  size_t tracks_checked = 0;
  const size_t t = rec.subscribe<pel_tracks_t>([&](const pel_tracks_t& m, const MessageInfo& i) {
    EXPECT_EQ(i.channel->topic, "/source/tracks");
    scans.push_back(m.scan);
    pelorus::Span<pel_track_t> tracks(m.tracks);
    ASSERT_EQ(tracks.size(), 3u);
    for (uint32_t k = 0; k < tracks.size(); ++k) {
      EXPECT_EQ(tracks[k].id, k + 1);
      EXPECT_EQ(tracks[k].status, uint32_t(PEL_TRACK_CONFIRMED));
      EXPECT_DOUBLE_EQ(tracks[k].state[0], double(m.scan) + k);
      EXPECT_DOUBLE_EQ(tracks[k].existence, 0.99);
      ++tracks_checked;
    }
  });
  std::vector<double> relayed;
  std::vector<int64_t> stamps;
  const size_t n = rec.subscribe<pel_nav_state_t>(
      [&](const pel_nav_state_t& m, const MessageInfo& i) {
        relayed.push_back(m.north_m);
        stamps.push_back(m.header.stamp_ns);
        EXPECT_EQ(i.channel->topic, "/relay/out");
      },
      "/relay/out");
  rec.read();
  ASSERT_NE(rec.selected(t), nullptr);
  EXPECT_EQ(rec.selected(t)->schema, PEL_SCHEMA_TRACKS);
  EXPECT_EQ(rec.selected(t)->version, PEL_SCHEMA_TRACKS_VERSION);
  ASSERT_NE(rec.selected(n), nullptr);
  EXPECT_EQ(rec.selected(n)->topic, "/relay/out");
  // 3 s at 10 Hz; each step's count is the scan number, in order.
  ASSERT_GE(scans.size(), 29u);
  for (size_t k = 0; k < scans.size(); ++k) EXPECT_EQ(scans[k], k + 1);
  EXPECT_EQ(tracks_checked, 3 * scans.size());
  ASSERT_FALSE(relayed.empty());
  for (size_t k = 0; k < relayed.size(); ++k) EXPECT_DOUBLE_EQ(relayed[k], double(k + 1) + 100);
  EXPECT_TRUE(std::is_sorted(stamps.begin(), stamps.end()));
  // Every channel is listed with its schema and message count.
  size_t nav_channels = 0;
  for (const auto& ch : rec.channels()) {
    if (ch.topic == "/source/tracks") {
      EXPECT_EQ(ch.messages, scans.size());
    }
    nav_channels += ch.schema == PEL_SCHEMA_NAV_STATE;
  }
  EXPECT_EQ(nav_channels, 2u);  // /source/out, /relay/out
}

TEST(RecordingReader, ChoosesBySchemaAndRefusesAnAmbiguousChoice) {
  {
    // Two channels carry NavState (/source/out, /relay/out): the reader does not guess.
    RecordingReader rec(recording().string());
    rec.subscribe<pel_nav_state_t>([](const pel_nav_state_t&, const MessageInfo&) {});
    try {
      rec.read();
      FAIL() << "read an ambiguous schema";
    } catch (const RecordingError& e) {
      const std::string w = e.what();
      EXPECT_NE(w.find("/source/out"), std::string::npos) << w;
      EXPECT_NE(w.find("/relay/out"), std::string::npos) << w;
      EXPECT_NE(w.find(PEL_SCHEMA_NAV_STATE), std::string::npos) << w;
    }
  }
  {
    // A topic whose schema is another type is refused, naming both.
    RecordingReader rec(recording().string());
    rec.subscribe<pel_tracks_t>([](const pel_tracks_t&, const MessageInfo&) {}, "/relay/out");
    try {
      rec.read();
      FAIL() << "read NavState as Tracks";
    } catch (const RecordingError& e) {
      const std::string w = e.what();
      EXPECT_NE(w.find("/relay/out carries " PEL_SCHEMA_NAV_STATE), std::string::npos) << w;
      EXPECT_NE(e.offset(), RecordingError::kNoOffset);
    }
  }
  {
    // A schema no channel carries is no error: nothing selected, nothing delivered.
    RecordingReader rec(recording().string());
    size_t seen = 0;
    const size_t g = rec.subscribe<pel_ground_truth_t>(
        [&](const pel_ground_truth_t&, const MessageInfo&) { ++seen; });
    rec.read();
    EXPECT_EQ(rec.selected(g), nullptr);
    EXPECT_EQ(seen, 0u);
  }
}

TEST(RecordingReader, DamageNamesTheFileAndTheByte) {
  const std::vector<char> good = bytes_of(recording());
  ASSERT_GT(good.size(), 1000u);
  {
    // One flipped byte in the middle of the data: the data CRC names where it ends.
    std::vector<char> b = good;
    b[b.size() / 3] ^= 0x5a;
    const fs::path p = write_copy(b, "flipped.mcap");
    RecordingReader rec(p.string());
    rec.subscribe<pel_tracks_t>([](const pel_tracks_t&, const MessageInfo&) {});
    try {
      rec.read();
      FAIL() << "read a damaged file";
    } catch (const RecordingError& e) {
      const std::string w = e.what();
      EXPECT_EQ(e.file(), p.string());
      EXPECT_EQ(w.rfind(p.string() + ": ", 0), 0u) << w;
      ASSERT_NE(e.offset(), RecordingError::kNoOffset) << w;
      EXPECT_GT(e.offset(), b.size() / 3) << w;
      EXPECT_NE(w.find("byte " + std::to_string(e.offset())), std::string::npos) << w;
    }
  }
  {
    // Cut in two: the record that is cut short is named.
    std::vector<char> b(good.begin(), good.begin() + std::ptrdiff_t(good.size() / 2));
    const fs::path p = write_copy(b, "truncated.mcap");
    RecordingReader rec(p.string());
    rec.subscribe<pel_tracks_t>([](const pel_tracks_t&, const MessageInfo&) {});
    try {
      rec.read();
      FAIL() << "read a truncated file";
    } catch (const RecordingError& e) {
      const std::string w = e.what();
      ASSERT_NE(e.offset(), RecordingError::kNoOffset) << w;
      EXPECT_LE(e.offset(), b.size()) << w;
      EXPECT_NE(w.find("byte " + std::to_string(e.offset())), std::string::npos) << w;
    }
  }
  // Not an MCAP file at all.
  const fs::path p = write_copy({'n', 'o', 't', ' ', 'm', 'c', 'a', 'p', '!'}, "text.mcap");
  EXPECT_THROW(RecordingReader{p.string()}, RecordingError);
}

}  // namespace
