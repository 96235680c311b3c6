// Host-side knowledge of the message schemas: layout for validation,
// serialisation (recording, transports) and field tables for export.
//
// Every schema comes from a C descriptor (pelorus/abi/schema.h): the built-in
// ones from the tables next to their structs in abi/msg/*.h, the others from
// the schema factory of a plugin library, registered when the library loads.
// A recording stores each schema's layout (describe_schema), so that export
// reads a message type the host was never told about.
//
// The serialised form of a message is its fixed struct (struct_size bytes,
// span pointers zeroed) padded to 8 bytes, followed by the bytes of each span
// in schema order, each padded to 8 bytes. It is little-endian and
// self-contained, so a message can cross a process boundary or be stored.
#pragma once

#include <pelorus/abi/schema.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <deque>
#include <string>
#include <vector>

namespace pelorus::host {

/// A descriptor as the host reads every growable ABI struct: the bytes its producer
/// compiled (struct_size, at most the host's struct), the host's newer fields left at
/// their defaults. Used for plugin, port, parameter, command, schema and field descriptors.
template <class T>
T grown_copy(const T* from) {
  T to{};
  std::memcpy(&to, from, std::min<size_t>(from->struct_size, sizeof(T)));
  to.struct_size = sizeof(T);
  return to;
}

enum class FieldType { F64, F32, I64, U64, I32, U32, I16, U16, I8, U8, Chars };

struct Field {
  std::string name;
  size_t offset;
  FieldType type;
  uint32_t count;      // chars length or array length; 1 for a single value
  bool array = false;  // a fixed array of `count` values (exported as a list)
  std::string unit;
  std::string doc;
};

struct SpanInfo {
  std::string name;
  size_t offset;     // offset of the pel_span_t in the message struct
  size_t item_size;  // sizeof the item type the host knows
  std::vector<Field> item_fields;
  std::string doc;
};

struct Schema {
  std::string name;
  uint32_t version;
  size_t size;  // sizeof the message struct the host knows
  std::vector<Field> fields;
  std::vector<SpanInfo> spans;
  std::string doc;
  std::string origin;  // "built-in" or the library that declared it
};

/// "f64", "u32", "char", ... as describe_schema writes it.
const char* field_type_name(FieldType t);

/// nullptr if the host does not know the schema.
const Schema* find_schema(const std::string& name);
/// The built-in schemas (in the order a recording declares them), then those
/// registered by plugin libraries, in the order they were registered.
const std::deque<Schema>& all_schemas();

/// Reads and checks a C descriptor (growable: fields beyond its struct_size
/// take their defaults). Empty string on success, else the reason, naming the
/// schema and the field ("schema 'x/1' field 'y': offset 40 + 8 bytes lies
/// beyond the struct size 44").
std::string schema_from_descriptor(const pel_schema_descriptor_t* d, Schema& out);
/// Checks a schema's layout (also one read back from a recording).
std::string check_schema(const Schema& s);
/// Empty string if `s` may be registered: unknown, or known with the same
/// layout (then registering it again changes nothing). Else the conflict.
std::string can_register(const Schema& s);
/// Registers a checked schema (no-op if the same layout is already known).
void register_schema(Schema s);
/// True if both describe the same layout (names, types, offsets, sizes).
bool same_layout(const Schema& a, const Schema& b);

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
/// The inverse of describe_schema, for a recording's schema of a type this
/// host does not know; false (with reason) if the text is not a valid layout.
bool parse_schema_description(const std::string& text, Schema& out, std::string* error);

}  // namespace pelorus::host
