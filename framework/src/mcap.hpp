// MCAP (https://mcap.dev/spec) writer and reader, written from the public
// specification. The writer produces what every MCAP reader and viewer can
// seek in: Header; Schemas, Channels and Metadata in the data section; the
// messages in Chunks (compressed with zstd or lz4, or stored), each followed by
// its MessageIndex records; DataEnd; a summary section (Schemas, Channels,
// Statistics, MetadataIndex, ChunkIndex, SummaryOffset); Footer. Pelorus
// messages use the "pelorus-c" encoding (see schema.hpp for the byte layout).
//
// Integrity: the writer checks every write and keeps the first error (with
// errno) instead of losing data silently. DataEnd carries the CRC-32 of the
// data section (every byte from the leading magic up to the DataEnd record),
// each Chunk the CRC of its uncompressed records and the Footer the CRC of the
// summary section; the reader verifies all three. A file without its
// DataEnd/Footer (the run crashed or was killed) is refused by default; in
// recovery mode the reader delivers every message of every complete chunk up to
// the damage and reports what is missing. Files of older hosts (unchunked, no
// summary) are read as before.
//
// Determinism: chunks close at a fixed uncompressed size and both compressors
// are deterministic for a given level, so the same messages give the same bytes.
#pragma once

#include <cstdint>
#include <cstdio>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace pelorus::host {

/// How chunks are compressed (`record_compression` in a graph).
enum class McapCompression { None, Lz4, Zstd };
/// "none", "lz4", "zstd" -> value; false for anything else.
bool parse_mcap_compression(const std::string& text, McapCompression* out);
/// The name as written in Chunk records: "", "lz4", "zstd".
const char* mcap_compression_name(McapCompression c);

struct McapWriterOptions {
  McapCompression compression = McapCompression::Zstd;
  /// A chunk is closed once its uncompressed records reach this size. Smaller
  /// chunks lose less to a crash (only the open chunk is lost) but index more.
  size_t chunk_size = size_t(1) << 20;
};

/// What a writer wrote (the host logs it; tests compare it with other readers).
struct McapWriterStats {
  uint64_t messages = 0;
  uint32_t schemas = 0;
  uint32_t channels = 0;
  uint32_t chunks = 0;
  uint32_t metadata = 0;
};

class McapWriter {
 public:
  McapWriter() = default;
  ~McapWriter();
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  bool open(const std::string& path, std::string* error, const McapWriterOptions& options = {});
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
  const McapWriterStats& stats() const { return stats_; }

 private:
  void record(uint8_t op, const std::vector<uint8_t>& body);
  void put(const void* data, size_t size);
  void flush_chunk();
  uint64_t write_summary();  // returns where the SummaryOffset records start
  std::FILE* f_ = nullptr;
  std::string path_;
  std::string error_;
  McapWriterOptions options_;
  uint64_t offset_ = 0;
  uint32_t crc_ = 0;          // running CRC-32 of the data section
  uint32_t summary_crc_ = 0;  // running CRC-32 of the summary section (once it starts)
  bool in_summary_ = false;
  uint16_t next_schema_ = 1;
  uint16_t next_channel_ = 0;
  McapWriterStats stats_;
  // The open chunk: its uncompressed records, time range and per-channel index.
  std::vector<uint8_t> chunk_;
  uint64_t chunk_start_time_ = 0, chunk_end_time_ = 0;
  std::map<uint16_t, std::vector<std::pair<uint64_t, uint64_t>>> chunk_index_;  // (time, offset)
  // For the summary section.
  std::vector<std::vector<uint8_t>> schema_records_, channel_records_;  // bodies, in id order
  std::vector<std::vector<uint8_t>> metadata_index_, chunk_indexes_;    // bodies
  std::map<uint16_t, uint64_t> channel_counts_;
  uint64_t message_start_ = UINT64_MAX, message_end_ = 0;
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
  uint64_t file_offset = 0;            // file byte of the Message record, or of its Chunk
  uint64_t chunk_offset = UINT64_MAX;  // byte of the record in its chunk's records; none: max
};

/// What a pass over a file found about its integrity.
struct McapIntegrity {
  bool complete = false;         // DataEnd, Footer and closing magic present
  bool crc_checked = false;      // the data section CRC was present (non-zero) and matched
  uint64_t end_of_data = 0;      // byte offset where reading stopped
  std::string missing;           // in recovery mode: what was missing or damaged (empty if none)
  uint64_t orphan_messages = 0;  // messages naming a channel no Channel record defined
  uint64_t chunks = 0;           // chunks read (0 in files of older hosts)
  std::string compression;       // of the chunks read: "zstd", "lz4", "none", "mixed" or ""
  bool summary_checked = false;  // the summary section CRC was present and matched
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
  struct Pass;  // one for_each pass (mcap.cpp)
  std::vector<uint8_t> bytes_;
  std::string path_;
  bool recover_ = false;
  McapIntegrity integrity_;
  std::map<uint16_t, McapChannel> channels_;
  std::map<uint16_t, McapSchemaRec> schemas_;
  std::map<std::string, std::map<std::string, std::string>> metadata_;
};

}  // namespace pelorus::host
