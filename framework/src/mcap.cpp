#include "mcap.hpp"

#include <cstring>
#include <fstream>
#include <iterator>

namespace pelorus::host {
namespace {

const uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};
enum : uint8_t {
  OP_HEADER = 0x01,
  OP_FOOTER = 0x02,
  OP_SCHEMA = 0x03,
  OP_CHANNEL = 0x04,
  OP_MESSAGE = 0x05,
  OP_METADATA = 0x0C,
  OP_DATA_END = 0x0F
};

void put_u16(std::vector<uint8_t>& b, uint16_t v) {
  for (int i = 0; i < 2; ++i) b.push_back(uint8_t(v >> (8 * i)));
}
void put_u32(std::vector<uint8_t>& b, uint32_t v) {
  for (int i = 0; i < 4; ++i) b.push_back(uint8_t(v >> (8 * i)));
}
void put_u64(std::vector<uint8_t>& b, uint64_t v) {
  for (int i = 0; i < 8; ++i) b.push_back(uint8_t(v >> (8 * i)));
}
void put_str(std::vector<uint8_t>& b, const std::string& s) {
  put_u32(b, uint32_t(s.size()));
  b.insert(b.end(), s.begin(), s.end());
}
void put_map(std::vector<uint8_t>& b, const std::map<std::string, std::string>& m) {
  std::vector<uint8_t> inner;
  for (const auto& [k, v] : m) {
    put_str(inner, k);
    put_str(inner, v);
  }
  put_u32(b, uint32_t(inner.size()));
  b.insert(b.end(), inner.begin(), inner.end());
}

struct Cursor {
  const uint8_t* p;
  const uint8_t* end;
  bool ok = true;
  uint64_t get(int n) {
    if (end - p < n) {
      ok = false;
      return 0;
    }
    uint64_t v = 0;
    for (int i = 0; i < n; ++i) v |= uint64_t(p[i]) << (8 * i);
    p += n;
    return v;
  }
  std::string str() {
    uint64_t n = get(4);
    if (!ok || uint64_t(end - p) < n) {
      ok = false;
      return {};
    }
    std::string s(reinterpret_cast<const char*>(p), n);
    p += n;
    return s;
  }
  std::map<std::string, std::string> map() {
    uint64_t n = get(4);
    std::map<std::string, std::string> m;
    if (!ok || uint64_t(end - p) < n) {
      ok = false;
      return m;
    }
    Cursor inner{p, p + n};
    while (inner.ok && inner.p < inner.end) {
      std::string k = inner.str();
      std::string v = inner.str();
      if (inner.ok) m[k] = v;
    }
    ok = inner.ok;
    p += n;
    return m;
  }
};

}  // namespace

McapWriter::~McapWriter() {
  close();
}

bool McapWriter::open(const std::string& path, std::string* error) {
  f_ = std::fopen(path.c_str(), "wb");
  if (!f_) {
    if (error) *error = "cannot open '" + path + "' for writing: " + std::strerror(errno);
    return false;
  }
  std::fwrite(kMagic, 1, 8, f_);
  std::vector<uint8_t> b;
  put_str(b, "pelorus");
  put_str(b, "pelorus-mcap");
  record(OP_HEADER, b);
  return true;
}

void McapWriter::record(uint8_t op, const std::vector<uint8_t>& body) {
  if (!f_) return;
  std::vector<uint8_t> h;
  h.push_back(op);
  put_u64(h, body.size());
  std::fwrite(h.data(), 1, h.size(), f_);
  if (!body.empty()) std::fwrite(body.data(), 1, body.size(), f_);
}

uint16_t McapWriter::add_schema(const std::string& name, const std::string& encoding,
                                const std::string& data) {
  uint16_t id = next_schema_++;
  std::vector<uint8_t> b;
  put_u16(b, id);
  put_str(b, name);
  put_str(b, encoding);
  put_str(b, data);
  record(OP_SCHEMA, b);
  return id;
}

uint16_t McapWriter::add_channel(uint16_t schema_id, const std::string& topic,
                                 const std::string& encoding,
                                 const std::map<std::string, std::string>& metadata) {
  uint16_t id = next_channel_++;
  std::vector<uint8_t> b;
  put_u16(b, id);
  put_u16(b, schema_id);
  put_str(b, topic);
  put_str(b, encoding);
  put_map(b, metadata);
  record(OP_CHANNEL, b);
  return id;
}

void McapWriter::add_metadata(const std::string& name,
                              const std::map<std::string, std::string>& kv) {
  std::vector<uint8_t> b;
  put_str(b, name);
  put_map(b, kv);
  record(OP_METADATA, b);
}

void McapWriter::write_message(uint16_t channel, uint32_t sequence, uint64_t log_time,
                               uint64_t publish_time, const uint8_t* data, size_t size) {
  if (!f_) return;
  std::vector<uint8_t> h;
  h.reserve(9 + 22);
  h.push_back(OP_MESSAGE);
  put_u64(h, 22 + size);
  put_u16(h, channel);
  put_u32(h, sequence);
  put_u64(h, log_time);
  put_u64(h, publish_time);
  std::fwrite(h.data(), 1, h.size(), f_);
  if (size) std::fwrite(data, 1, size, f_);
}

void McapWriter::close() {
  if (!f_) return;
  std::vector<uint8_t> b;
  put_u32(b, 0);  // data section CRC: 0 = not computed (allowed by the spec)
  record(OP_DATA_END, b);
  b.clear();
  put_u64(b, 0);  // no summary section
  put_u64(b, 0);
  put_u32(b, 0);
  record(OP_FOOTER, b);
  std::fwrite(kMagic, 1, 8, f_);
  std::fclose(f_);
  f_ = nullptr;
}

bool McapReader::open(const std::string& path, std::string* error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    if (error) *error = "cannot open '" + path + "'";
    return false;
  }
  bytes_.assign(std::istreambuf_iterator<char>(in), {});
  if (bytes_.size() < 8 || std::memcmp(bytes_.data(), kMagic, 8) != 0) {
    if (error) *error = "'" + path + "' is not an MCAP file (bad magic)";
    return false;
  }
  return true;
}

bool McapReader::for_each(const std::function<void(const McapMessage&)>& fn, std::string* error) {
  Cursor c{bytes_.data() + 8, bytes_.data() + bytes_.size()};
  while (c.p < c.end) {
    if (c.end - c.p == 8 && std::memcmp(c.p, kMagic, 8) == 0) return true;
    uint8_t op = uint8_t(c.get(1));
    uint64_t len = c.get(8);
    if (!c.ok || uint64_t(c.end - c.p) < len) {
      if (error) *error = "truncated record at byte " + std::to_string(c.p - bytes_.data());
      return false;
    }
    Cursor r{c.p, c.p + len};
    switch (op) {
      case OP_SCHEMA: {
        McapSchemaRec s;
        s.id = uint16_t(r.get(2));
        s.name = r.str();
        s.encoding = r.str();
        s.data = r.str();
        schemas_[s.id] = s;
        break;
      }
      case OP_CHANNEL: {
        McapChannel ch;
        ch.id = uint16_t(r.get(2));
        ch.schema_id = uint16_t(r.get(2));
        ch.topic = r.str();
        ch.encoding = r.str();
        ch.metadata = r.map();
        channels_[ch.id] = ch;
        break;
      }
      case OP_METADATA: {
        std::string name = r.str();
        metadata_[name] = r.map();
        break;
      }
      case OP_MESSAGE: {
        McapMessage m;
        m.channel = uint16_t(r.get(2));
        m.sequence = uint32_t(r.get(4));
        m.log_time = r.get(8);
        m.publish_time = r.get(8);
        m.data = r.p;
        m.size = size_t(r.end - r.p);
        if (r.ok) fn(m);
        break;
      }
      case OP_FOOTER:
        return true;
      default:
        break;
    }
    if (!r.ok) {
      if (error) *error = "malformed record (opcode " + std::to_string(op) + ")";
      return false;
    }
    c.p += len;
  }
  return true;
}

}  // namespace pelorus::host
