// SPDX-License-Identifier: Apache-2.0
// Pelorus C++ SDK: reading a recording back as typed messages.
//
// A recording is the MCAP file `pelorus run` writes (record: in a graph). A
// tool or a plugin that evaluates a run reads it here instead of spawning
// `pelorus export` and parsing text: RecordingReader decodes each message into
// its C struct (pelorus/abi/msg/*.h, or a plugin's own PEL_MESSAGE type) with
// the host's own MCAP reader and serialisation, compiled into the small static
// library pelorus::recording (link it; the rest of the SDK is header-only).
//
// Channels are chosen by what they carry, not by what a graph called them:
// `subscribe<pel_tracks_t>(fn)` takes the one channel whose schema is
// pelorus.msg.Tracks, whatever node published it; where a recording holds
// several, a role's standard port name ("tracks", not "preliminary") or a topic
// ("/tracker/tracks") says which. One read() is one pass over
// the file for every subscription.
//
//   pelorus::RecordingReader rec("out/run.mcap");
//   rec.subscribe<pel_ground_truth_t>([&](const pel_ground_truth_t& m, const pelorus::MessageInfo&)
//   {
//     for (const pel_vessel_truth_t& v : pelorus::Span<pel_vessel_truth_t>(m.vessels)) ...
//   });
//   rec.read();
//
// Errors throw RecordingError, naming the file and the byte offset where the
// damage is (a truncated or corrupt chunk, a CRC mismatch, a message that does
// not decode), the schema and topic where a channel does not fit. Messages and
// their spans are valid only during the callback.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <pelorus/sdk/messages.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace pelorus {

/// What went wrong, where: "FILE: why", the why naming the byte ("... at byte N").
/// offset() is that byte, kNoOffset when the problem is not at a place in the file
/// (a missing file, an ambiguous choice).
class RecordingError : public std::runtime_error {
 public:
  static constexpr uint64_t kNoOffset = UINT64_MAX;
  RecordingError(const std::string& file, uint64_t offset, const std::string& why);
  const std::string& file() const { return file_; }
  uint64_t offset() const { return offset_; }

 private:
  std::string file_;
  uint64_t offset_;
};

/// A channel of the recording: its topic and the schema of its messages.
struct RecordedChannel {
  uint16_t id = 0;
  std::string topic;      // "/tracker/tracks"
  std::string schema;     // "pelorus.msg.Tracks" (without the version)
  uint32_t version = 0;   // major version of the schema, 0 if the name carries none
  std::string encoding;   // "pelorus-c" for messages, "json" for host events
  uint64_t messages = 0;  // messages seen on it by read()
};

/// Where a delivered message came from.
struct MessageInfo {
  const RecordedChannel* channel = nullptr;
  uint64_t log_time_ns = 0;  // when the host recorded it (the graph clock)
  uint32_t sequence = 0;
  uint64_t offset = 0;  // file byte of its record, or of the chunk holding it
};

class RecordingReader {
 public:
  /// Opens `path` (read into memory). Throws RecordingError if it is not an MCAP file.
  explicit RecordingReader(const std::string& path);
  ~RecordingReader();
  RecordingReader(RecordingReader&&) noexcept;
  RecordingReader& operator=(RecordingReader&&) noexcept;

  using RawCallback = std::function<void(const void* message, const MessageInfo&)>;

  /// Delivers every message of type T as fn(const T&, const MessageInfo&): from
  /// `topic` if given (its schema must be T's), else from the one channel whose
  /// schema is T's. Where several carry it, `port` (a role's standard port name,
  /// sdk/kinds.hpp: "tracks" of a tracker) picks the one published on that port;
  /// still several: read() throws, naming them. Returns the index for selected().
  template <class T, class Fn>
  size_t subscribe(Fn fn, const std::string& topic = {}, const std::string& port = {}) {
    return subscribe_schema(
        MessageTraits<T>::descriptor(), topic,
        [fn = std::move(fn)](const void* m, const MessageInfo& info) {
          fn(*static_cast<const T*>(m), info);
        },
        port);
  }
  /// The same for a schema given by its descriptor (the message is a struct of
  /// descriptor->size bytes whose spans point into the reader's buffer).
  size_t subscribe_schema(const pel_schema_descriptor_t* descriptor, const std::string& topic,
                          RawCallback fn, const std::string& port = {});

  /// One pass over the file, delivering messages in file order. A recording that
  /// has no channel for a subscription is not an error: see selected().
  void read();

  /// After read(): the channel subscription `index` read, nullptr if none fitted.
  const RecordedChannel* selected(size_t index) const;
  /// After read(): every channel of the recording, by id.
  const std::vector<RecordedChannel>& channels() const;
  const std::string& path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pelorus
