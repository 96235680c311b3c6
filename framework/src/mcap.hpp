// Minimal MCAP (https://mcap.dev/spec) writer and reader, written from the
// public specification. Unchunked: Header, Schemas, Channels, Metadata and
// Messages in the data section, then DataEnd and Footer. Existing MCAP tools
// and viewers read such files; Pelorus messages use the "pelorus-c" encoding
// (see schema.hpp for the byte layout).
//
// Integrity: the writer checks every write and keeps the first error (with
// errno) instead of losing data silently; DataEnd carries the CRC-32 of the
// data section as the specification defines it (every byte from the leading
// magic up to the DataEnd record), which the reader verifies. A file without
// its DataEnd/Footer (the run crashed or was killed) is refused by default;
// in recovery mode the reader delivers every complete record up to the damage
// and reports what is missing.
#pragma once

#include <cstdint>
#include <cstdio>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace pelorus::host {

class McapWriter {
 public:
  McapWriter() = default;
  ~McapWriter();
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  bool open(const std::string& path, std::string* error);
  uint16_t add_schema(const std::string& name, const std::string& encoding,
                      const std::string& data);
  uint16_t add_channel(uint16_t schema_id, const std::string& topic, const std::string& encoding,
                       const std::map<std::string, std::string>& metadata);
  void add_metadata(const std::string& name, const std::map<std::string, std::string>& kv);
  /// False once any write has failed (see error()).
  bool write_message(uint16_t channel, uint32_t sequence, uint64_t log_time, uint64_t publish_time,
                     const uint8_t* data, size_t size);
  /// Writes DataEnd, Footer and the closing magic, flushes and closes. Idempotent.
  /// False if this or any earlier write failed.
  bool close();
  bool is_open() const { return f_ != nullptr; }
  bool failed() const { return !error_.empty(); }
  /// The first write error: "writing PATH failed at byte N: strerror(errno)".
  const std::string& error() const { return error_; }

 private:
  void record(uint8_t op, const std::vector<uint8_t>& body);
  void put(const void* data, size_t size);
  std::FILE* f_ = nullptr;
  std::string path_;
  std::string error_;
  uint64_t offset_ = 0;
  uint32_t crc_ = 0;  // running CRC-32 state of the data section
  uint16_t next_schema_ = 1;
  uint16_t next_channel_ = 0;
};

/// CRC-32 (ISO-HDLC, zlib's) of `size` bytes, continuing from `crc` (0 to start).
uint32_t crc32_update(uint32_t crc, const void* data, size_t size);

struct McapChannel {
  uint16_t id;
  uint16_t schema_id;
  std::string topic;
  std::string encoding;
  std::map<std::string, std::string> metadata;
};

struct McapSchemaRec {
  uint16_t id;
  std::string name;
  std::string encoding;
  std::string data;
};

struct McapMessage {
  uint16_t channel;
  uint32_t sequence;
  uint64_t log_time;
  uint64_t publish_time;
  const uint8_t* data;
  size_t size;
};

/// What a pass over a file found about its integrity.
struct McapIntegrity {
  bool complete = false;         // DataEnd, Footer and closing magic present
  bool crc_checked = false;      // the data section CRC was present (non-zero) and matched
  uint64_t end_of_data = 0;      // byte offset where reading stopped
  std::string missing;           // in recovery mode: what was missing or damaged (empty if none)
  uint64_t orphan_messages = 0;  // messages naming a channel no Channel record defined
};

/// Reads a whole file and calls back per message in file order.
class McapReader {
 public:
  bool open(const std::string& path, std::string* error);
  /// The same on bytes already in memory (tests, fuzzing).
  bool open_memory(std::vector<uint8_t> bytes, std::string* error = nullptr);
  /// Recovery mode: deliver every complete record up to the first damage
  /// (a truncated record, a missing footer, a bad CRC) instead of failing.
  void set_recover(bool on) { recover_ = on; }
  /// Iterates messages; returns false on a malformed record (error set). The
  /// data section CRC is checked when DataEnd is reached, after the messages:
  /// call verify() first where nothing may be delivered from a damaged file.
  bool for_each(const std::function<void(const McapMessage&)>& fn, std::string* error);
  /// One pass without callbacks (records, CRC, footer).
  bool verify(std::string* error) {
    return for_each([](const McapMessage&) {}, error);
  }
  const McapIntegrity& integrity() const { return integrity_; }
  const std::map<uint16_t, McapChannel>& channels() const { return channels_; }
  const std::map<uint16_t, McapSchemaRec>& schemas() const { return schemas_; }
  const std::map<std::string, std::map<std::string, std::string>>& metadata() const {
    return metadata_;
  }

 private:
  std::vector<uint8_t> bytes_;
  std::string path_;
  bool recover_ = false;
  McapIntegrity integrity_;
  std::map<uint16_t, McapChannel> channels_;
  std::map<uint16_t, McapSchemaRec> schemas_;
  std::map<std::string, std::map<std::string, std::string>> metadata_;
};

}  // namespace pelorus::host
