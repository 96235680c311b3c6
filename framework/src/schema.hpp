// Host-side knowledge of the ABI message schemas: layout for validation,
// serialisation (recording, future transports) and field tables for export.
//
// The serialised form of a message is its fixed struct (struct_size bytes,
// span pointers zeroed) padded to 8 bytes, followed by the bytes of each span
// in schema order, each padded to 8 bytes. It is little-endian and
// self-contained, so a message can cross a process boundary or be stored.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace pelorus::host {

enum class FieldType { F64, I64, U64, I32, U32, Chars, F64Array };

struct Field {
  const char* name;
  size_t offset;
  FieldType type;
  uint32_t count;  // chars length or array length
};

struct SpanInfo {
  const char* name;
  size_t offset;     // offset of the pel_span_t in the message struct
  size_t item_size;  // sizeof the item type the host knows
  std::vector<Field> item_fields;
};

struct Schema {
  std::string name;
  uint32_t version;
  size_t size;  // sizeof the message struct the host knows
  std::vector<Field> fields;
  std::vector<SpanInfo> spans;
};

/// nullptr if the host does not know the schema.
const Schema* find_schema(const std::string& name);
const std::vector<Schema>& all_schemas();

/// Empty string if `msg` is well-formed for `schema`, else the reason.
std::string validate_message(const Schema& schema, const void* msg);

/// An 8-byte aligned message buffer: first the struct (at least schema.size
/// bytes, zero-padded), then the span payloads. After serialise_into() its
/// first `size` bytes are the serialised form (span pointers null); after
/// patch_spans() the spans point into the buffer, so `view()` is a message.
class MessageBuffer {
 public:
  const void* view() const { return words_.data(); }
  const uint8_t* bytes() const { return reinterpret_cast<const uint8_t*>(words_.data()); }
  std::vector<uint64_t> words_;
  uint32_t struct_size = 0;
  size_t size = 0;  // bytes of the serialised form
};

/// Deep copy of a validated message into its serialised form.
void serialise_into(const Schema& schema, const void* msg, MessageBuffer& out);
/// Points the spans of a serialised buffer at its payloads; false (with reason)
/// if they do not fit, which only happens for bytes read from outside.
bool patch_spans(const Schema& schema, MessageBuffer& buf, std::string* error);
/// Rebuild a view from serialised bytes; false (with reason) if malformed.
bool deserialise(const Schema& schema, const uint8_t* data, size_t size, MessageBuffer& out,
                 std::string* error);

/// A human-readable layout description (stored as the MCAP schema data).
std::string describe_schema(const Schema& schema);

}  // namespace pelorus::host
