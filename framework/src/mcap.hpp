// Minimal MCAP (https://mcap.dev/spec) writer and reader, written from the
// public specification. Unchunked: Header, Schemas, Channels, Metadata and
// Messages in the data section, then DataEnd and Footer. Existing MCAP tools
// and viewers read such files; Pelorus messages use the "pelorus-c" encoding
// (see schema.hpp for the byte layout).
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
  void write_message(uint16_t channel, uint32_t sequence, uint64_t log_time, uint64_t publish_time,
                     const uint8_t* data, size_t size);
  /// Writes DataEnd, Footer and the closing magic. Idempotent.
  void close();
  bool is_open() const { return f_ != nullptr; }

 private:
  void record(uint8_t op, const std::vector<uint8_t>& body);
  std::FILE* f_ = nullptr;
  uint16_t next_schema_ = 1;
  uint16_t next_channel_ = 0;
};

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

/// Reads a whole file and calls back per message in file order.
class McapReader {
 public:
  bool open(const std::string& path, std::string* error);
  /// Iterates messages; returns false on a malformed record (error set).
  bool for_each(const std::function<void(const McapMessage&)>& fn, std::string* error);
  const std::map<uint16_t, McapChannel>& channels() const { return channels_; }
  const std::map<uint16_t, McapSchemaRec>& schemas() const { return schemas_; }
  const std::map<std::string, std::map<std::string, std::string>>& metadata() const {
    return metadata_;
  }

 private:
  std::vector<uint8_t> bytes_;
  std::map<uint16_t, McapChannel> channels_;
  std::map<uint16_t, McapSchemaRec> schemas_;
  std::map<std::string, std::map<std::string, std::string>> metadata_;
};

}  // namespace pelorus::host
