#include "schema.hpp"

#include <pelorus/abi/messages.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

namespace pelorus::host {
namespace {

struct TypeInfo {
  uint32_t c_type;
  FieldType type;
  const char* name;  // as describe_schema writes it
  size_t size;
};
constexpr TypeInfo kTypes[] = {
    {PEL_FIELD_F64, FieldType::F64, "f64", 8},     {PEL_FIELD_F32, FieldType::F32, "f32", 4},
    {PEL_FIELD_I64, FieldType::I64, "i64", 8},     {PEL_FIELD_U64, FieldType::U64, "u64", 8},
    {PEL_FIELD_I32, FieldType::I32, "i32", 4},     {PEL_FIELD_U32, FieldType::U32, "u32", 4},
    {PEL_FIELD_I16, FieldType::I16, "i16", 2},     {PEL_FIELD_U16, FieldType::U16, "u16", 2},
    {PEL_FIELD_I8, FieldType::I8, "i8", 1},        {PEL_FIELD_U8, FieldType::U8, "u8", 1},
    {PEL_FIELD_CHARS, FieldType::Chars, "char", 1}};

const TypeInfo* type_info(FieldType t) {
  for (const auto& i : kTypes)
    if (i.type == t) return &i;
  return nullptr;
}

constexpr uint32_t kMaxStructSize = 1u << 20;  // as validate_message's bound on struct_size
constexpr uint32_t kMaxFields = 4096;

std::string str(const char* s) {
  return s ? std::string(s) : std::string();
}

// Fields of one struct (the message, or a span item) into `fields`/`spans`.
std::string read_fields(const pel_field_descriptor_t* first, uint32_t count, bool top,
                        const std::string& where, std::vector<Field>& fields,
                        std::vector<SpanInfo>* spans) {
  if (count == 0) return {};
  if (count > kMaxFields)
    return where + ": " + std::to_string(count) + " fields (at most " + std::to_string(kMaxFields) +
           ")";
  // type, name, offset and count are read unconditionally.
  if (!first) return where + ": field_count is " + std::to_string(count) + " but fields is NULL";
  if (first->struct_size < offsetof(pel_field_descriptor_t, count) + sizeof(uint32_t))
    return where + ": field descriptors of " + std::to_string(first->struct_size) +
           " bytes are smaller than the 1.1 layout (" +
           std::to_string(offsetof(pel_field_descriptor_t, count) + sizeof(uint32_t)) + ")";
  for (uint32_t i = 0; i < count; ++i) {
    pel_field_descriptor_t f = grown_copy(pel_field_at(first, i));
    f.struct_size = first->struct_size;  // every element has the first's size
    std::string name = f.name ? f.name : "";
    std::string fw =
        where + " field " + (name.empty() ? "#" + std::to_string(i) : "'" + name + "'");
    if (f.type == PEL_FIELD_SPAN) {
      if (!top || !spans) return fw + ": a span inside a span item (items hold no pointers)";
      if (f.struct_size < offsetof(pel_field_descriptor_t, item_fields) + sizeof(void*))
        return fw + ": a span field needs the item_size/item_fields of the 1.1 layout";
      if (f.count != 0) return fw + ": a span has count 0, not " + std::to_string(f.count);
      if (f.item_size == 0 || f.item_size > kMaxStructSize)
        return fw + ": item_size " + std::to_string(f.item_size) + " (must be 1.." +
               std::to_string(kMaxStructSize) + ")";
      SpanInfo sp{name, f.offset, f.item_size, {}, str(f.doc)};
      if (auto e = read_fields(f.item_fields, f.item_field_count, false, fw + " item",
                               sp.item_fields, nullptr);
          !e.empty())
        return e;
      spans->push_back(std::move(sp));
      continue;
    }
    const TypeInfo* ti = nullptr;
    for (const auto& t : kTypes)
      if (t.c_type == f.type) ti = &t;
    if (!ti) return fw + ": unknown field type " + std::to_string(f.type);
    if (f.type == PEL_FIELD_CHARS && f.count == 0)
      return fw + ": a chars field needs its length in count";
    Field out{name,
              f.offset,
              ti->type,
              std::max<uint32_t>(f.count, 1u),
              f.type != PEL_FIELD_CHARS && f.count > 0,
              str(f.unit),
              str(f.doc)};
    fields.push_back(std::move(out));
  }
  return {};
}

bool valid_name(const std::string& n, bool allow_slash) {
  if (n.empty() || n.size() > 200) return false;
  for (char c : n)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' ||
          (allow_slash && c == '/')))
      return false;
  return true;
}

// Checks one struct's fields: names, bounds, overlaps (bytes [0, reserved) are the host's).
std::string check_struct(const std::string& where, size_t size, size_t reserved,
                         const std::vector<Field>& fields, const std::vector<SpanInfo>* spans) {
  struct Extent {
    size_t begin, end;
    std::string name;
  };
  std::vector<Extent> ext;
  std::vector<std::string> names;
  auto add = [&](const std::string& name, size_t off, size_t len) -> std::string {
    std::string fw = where + " field '" + name + "'";
    if (!valid_name(name, false)) return fw + ": a name must be [A-Za-z0-9_.]+";
    if (std::find(names.begin(), names.end(), name) != names.end())
      return fw + ": the name is used twice";
    names.push_back(name);
    if (off > size || len > size - off)
      return fw + ": offset " + std::to_string(off) + " + " + std::to_string(len) +
             " bytes lies beyond the struct size " + std::to_string(size);
    if (off < reserved)
      return fw + ": offset " + std::to_string(off) + " overlaps the header's struct_size/flags";
    ext.push_back({off, off + len, name});
    return {};
  };
  for (const auto& f : fields) {
    const TypeInfo* ti = type_info(f.type);
    if (auto e = add(f.name, f.offset, ti->size * f.count); !e.empty()) return e;
  }
  if (spans)
    for (const auto& sp : *spans) {
      if (auto e = add(sp.name, sp.offset, sizeof(pel_span_t)); !e.empty()) return e;
      if (auto e = check_struct(where + " span '" + sp.name + "' item", sp.item_size, 0,
                                sp.item_fields, nullptr);
          !e.empty())
        return e;
    }
  std::sort(ext.begin(), ext.end(),
            [](const Extent& a, const Extent& b) { return a.begin < b.begin; });
  for (size_t i = 1; i < ext.size(); ++i)
    if (ext[i].begin < ext[i - 1].end)
      return where + " field '" + ext[i].name + "': bytes " + std::to_string(ext[i].begin) + ".." +
             std::to_string(ext[i].end) + " overlap field '" + ext[i - 1].name + "' (bytes " +
             std::to_string(ext[i - 1].begin) + ".." + std::to_string(ext[i - 1].end) + ")";
  return {};
}

// In this order: a recording's schema ids follow it.
std::deque<Schema> build() {
  using Fn = const pel_schema_descriptor_t* (*)();
  const Fn builtin[] = {
      pel_schema_nav_state,         pel_schema_ground_truth,       pel_schema_radar_spokes,
      pel_schema_radar_plots,       pel_schema_radar_status,       pel_schema_tracks,
      pel_schema_obstacles,         pel_schema_guidance_reference, pel_schema_colav_command,
      pel_schema_colav_diagnostics, pel_schema_actuator_command,   pel_schema_ais_targets};
  std::deque<Schema> s;
  for (Fn f : builtin) {
    Schema x;
    // A built-in table that does not check is a bug of this build, caught by the tests.
    if (auto e = schema_from_descriptor(f(), x); !e.empty()) throw std::logic_error(e);
    x.origin = "built-in";
    s.push_back(std::move(x));
  }
  return s;
}

std::deque<Schema>& schemas() {
  static std::deque<Schema> s = build();
  return s;
}

constexpr uint64_t kMaxSpanBytes = 512ull << 20;  // a sanity bound, far above a radar revolution

size_t pad8(size_t n) {
  return (n + 7) & ~size_t(7);
}

}  // namespace

const char* field_type_name(FieldType t) {
  return type_info(t)->name;
}

const std::deque<Schema>& all_schemas() {
  return schemas();
}

const Schema* find_schema(const std::string& name) {
  for (const auto& s : schemas())
    if (s.name == name) return &s;
  return nullptr;
}

std::string schema_from_descriptor(const pel_schema_descriptor_t* d, Schema& out) {
  if (!d) return "a NULL schema descriptor";
  if (d->struct_size < offsetof(pel_schema_descriptor_t, fields) + sizeof(void*))
    return "a schema descriptor of " + std::to_string(d->struct_size) +
           " bytes, smaller than the 1.1 layout";
  pel_schema_descriptor_t c = grown_copy(d);
  out = Schema{};
  out.name = str(c.name);
  out.version = c.version;
  out.size = c.size;
  out.doc = str(c.doc);
  const std::string where = "schema '" + out.name + "/" + std::to_string(c.version) + "'";
  if (auto e = read_fields(c.fields, c.field_count, true, where, out.fields, &out.spans);
      !e.empty())
    return e;
  return check_schema(out);
}

std::string check_schema(const Schema& s) {
  const std::string where = "schema '" + s.name + "/" + std::to_string(s.version) + "'";
  if (!valid_name(s.name, false)) return where + ": a schema name must be [A-Za-z0-9_.]+";
  if (s.version == 0) return where + ": version must be >= 1";
  if (s.size < sizeof(pel_header_t) || s.size > kMaxStructSize)
    return where + ": struct size " + std::to_string(s.size) + " (must be " +
           std::to_string(sizeof(pel_header_t)) + ".." + std::to_string(kMaxStructSize) +
           ": a message starts with pel_header_t)";
  return check_struct(where, s.size, offsetof(pel_header_t, stamp_ns), s.fields, &s.spans);
}

bool same_layout(const Schema& a, const Schema& b) {
  return a.name == b.name && a.version == b.version && describe_schema(a) == describe_schema(b);
}

std::string can_register(const Schema& s) {
  const Schema* known = find_schema(s.name);
  if (!known || same_layout(*known, s)) return {};
  return "schema '" + s.name + "/" + std::to_string(s.version) + "' is already known (" +
         known->origin + ") as version " + std::to_string(known->version) +
         " with another layout:\n" + describe_schema(*known) + "this library declares:\n" +
         describe_schema(s);
}

void register_schema(Schema s) {
  if (find_schema(s.name)) return;
  schemas().push_back(std::move(s));
}

std::string validate_message(const Schema& schema, const void* msg) {
  if (!msg) return "null message pointer";
  pel_header_t h;
  std::memcpy(&h, msg, sizeof h);
  // A producer built against an older minor may be smaller, but never smaller
  // than version 1 of the struct, which is what the host knows.
  if (h.struct_size < schema.size || h.struct_size > (1u << 20)) {
    return "struct_size " + std::to_string(h.struct_size) + " does not fit " + schema.name +
           " (expected >= " + std::to_string(schema.size) + ")";
  }
  for (const auto& sp : schema.spans) {
    pel_span_t span;
    std::memcpy(&span, static_cast<const uint8_t*>(msg) + sp.offset, sizeof span);
    if (span.count == 0) continue;
    if (!span.data)
      return std::string("span '") + sp.name + std::string("' has count ") +
             std::to_string(span.count) + " but a null data pointer";
    if (span.stride < sp.item_size)
      return "span '" + std::string(sp.name) + "' stride " + std::to_string(span.stride) +
             " is smaller than the item size " + std::to_string(sp.item_size);
    if (uint64_t(span.count) * span.stride > kMaxSpanBytes)
      return "span '" + std::string(sp.name) + "' is larger than " + std::to_string(kMaxSpanBytes) +
             " bytes";
  }
  return {};
}

void serialise_into(const Schema& schema, const void* msg, MessageBuffer& out) {
  pel_header_t h;
  std::memcpy(&h, msg, sizeof h);
  size_t fixed = pad8(std::max<size_t>(h.struct_size, schema.size));
  size_t total = fixed;
  std::vector<pel_span_t> spans(schema.spans.size());
  for (size_t i = 0; i < schema.spans.size(); ++i) {
    std::memcpy(&spans[i], static_cast<const uint8_t*>(msg) + schema.spans[i].offset,
                sizeof(pel_span_t));
    total += pad8(size_t(spans[i].count) * spans[i].stride);
  }
  out.words_.assign(total / 8, 0);
  out.struct_size = h.struct_size;
  out.size = total;
  auto* base = reinterpret_cast<uint8_t*>(out.words_.data());
  std::memcpy(base, msg, h.struct_size);
  size_t pos = fixed;
  for (size_t i = 0; i < spans.size(); ++i) {
    size_t n = size_t(spans[i].count) * spans[i].stride;
    if (n) std::memcpy(base + pos, spans[i].data, n);
    // The producer's pointer means nothing outside its call: store null.
    std::memset(base + schema.spans[i].offset + offsetof(pel_span_t, data), 0, sizeof(void*));
    pos += pad8(n);
  }
}

bool patch_spans(const Schema& schema, MessageBuffer& buf, std::string* error) {
  auto* base = reinterpret_cast<uint8_t*>(buf.words_.data());
  size_t pos = pad8(buf.struct_size);
  for (const auto& sp : schema.spans) {
    pel_span_t span;
    std::memcpy(&span, base + sp.offset, sizeof span);
    size_t n = size_t(span.count) * span.stride;
    if (span.count && span.stride < sp.item_size) {
      if (error) *error = "bad stride in span " + std::string(sp.name);
      return false;
    }
    if (pos + n > buf.size) {
      if (error) *error = "span '" + std::string(sp.name) + "' runs past the end";
      return false;
    }
    span.data = n ? base + pos : nullptr;
    std::memcpy(base + sp.offset, &span, sizeof span);
    pos += pad8(n);
  }
  return true;
}

bool deserialise(const Schema& schema, const uint8_t* data, size_t size, MessageBuffer& out,
                 std::string* error) {
  if (size < sizeof(pel_header_t)) {
    if (error) *error = "message shorter than its header";
    return false;
  }
  pel_header_t h;
  std::memcpy(&h, data, sizeof h);
  if (h.struct_size < schema.size || h.struct_size > size) {
    if (error)
      *error = "struct_size " + std::to_string(h.struct_size) + " inconsistent with " +
               std::to_string(size) + " bytes";
    return false;
  }
  // Room for the whole struct the host knows even if the bytes end early.
  out.words_.assign(pad8(std::max(size, schema.size)) / 8, 0);
  out.struct_size = h.struct_size;
  out.size = size;
  std::memcpy(out.words_.data(), data, size);
  return patch_spans(schema, out, error);
}

std::string describe_schema(const Schema& schema) {
  std::ostringstream o;
  o << schema.name << "/" << schema.version << " size " << schema.size << "\n";
  auto field = [&](const char* indent, const Field& f) {
    o << indent << f.name << " @" << f.offset << " " << type_info(f.type)->name
      << (f.array ? "[]" : "") << "x" << f.count << "\n";
  };
  for (const auto& f : schema.fields) field("  ", f);
  for (const auto& sp : schema.spans) {
    o << "  span " << sp.name << " @" << sp.offset << " item " << sp.item_size << "\n";
    for (const auto& f : sp.item_fields) field("    ", f);
  }
  return o.str();
}

bool parse_schema_description(const std::string& text, Schema& out, std::string* error) {
  auto fail = [&](size_t line, const std::string& why) {
    if (error) *error = "schema description line " + std::to_string(line) + ": " + why;
    return false;
  };
  auto number = [](const std::string& t, size_t& v) {
    if (t.empty() || t.size() > 9 || t.find_first_not_of("0123456789") != std::string::npos)
      return false;
    v = std::stoul(t);
    return true;
  };
  out = Schema{};
  out.origin = "recording";
  std::istringstream in(text);
  std::string line;
  size_t n = 0;
  while (std::getline(in, line)) {
    ++n;
    std::istringstream ls(line);
    std::vector<std::string> tok;
    for (std::string t; ls >> t;) tok.push_back(t);
    size_t indent = line.find_first_not_of(' ');
    if (n == 1) {
      size_t slash = tok.empty() ? std::string::npos : tok[0].rfind('/');
      size_t v = 0, size = 0;
      if (tok.size() != 3 || slash == std::string::npos || tok[1] != "size" ||
          !number(tok[0].substr(slash + 1), v) || !number(tok[2], size))
        return fail(n, "expected 'NAME/VERSION size BYTES'");
      out.name = tok[0].substr(0, slash);
      out.version = uint32_t(v);
      out.size = size;
      continue;
    }
    if (tok.empty()) continue;
    size_t off = 0, count = 0;
    if (indent == 2 && tok.size() == 5 && tok[0] == "span" && tok[2][0] == '@' &&
        tok[3] == "item") {
      size_t item = 0;
      if (!number(tok[2].substr(1), off) || !number(tok[4], item) || item == 0)
        return fail(n, "expected 'span NAME @OFFSET item BYTES'");
      out.spans.push_back({tok[1], off, item, {}, ""});
      continue;
    }
    size_t x = tok.size() == 3 ? tok[2].rfind('x') : std::string::npos;
    if ((indent != 2 && indent != 4) || x == std::string::npos || tok[1].empty() ||
        tok[1][0] != '@' || !number(tok[1].substr(1), off) ||
        !number(tok[2].substr(x + 1), count) || count == 0)
      return fail(n, "expected 'NAME @OFFSET TYPExCOUNT'");
    std::string type = tok[2].substr(0, x);
    bool array = type.size() > 2 && type.compare(type.size() - 2, 2, "[]") == 0;
    if (array) type.resize(type.size() - 2);
    const TypeInfo* ti = nullptr;
    for (const auto& t : kTypes)
      if (type == t.name) ti = &t;
    if (!ti || (array && ti->type == FieldType::Chars) ||
        (!array && ti->type != FieldType::Chars && count != 1))
      return fail(n, "unknown field type '" + tok[2].substr(0, x) + "'");
    Field f{tok[0], off, ti->type, uint32_t(count), array, "", ""};
    if (indent == 2 && out.spans.empty())
      out.fields.push_back(std::move(f));
    else if (indent == 4 && !out.spans.empty())
      out.spans.back().item_fields.push_back(std::move(f));
    else
      return fail(n, "a field out of place");
  }
  if (n == 0) return fail(1, "empty");
  if (auto e = check_schema(out); !e.empty()) {
    if (error) *error = e;
    return false;
  }
  return true;
}

}  // namespace pelorus::host
