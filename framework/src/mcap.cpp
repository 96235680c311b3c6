#include "mcap.hpp"

#include <array>
#include <cerrno>
#include <cstring>
#include <filesystem>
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

uint32_t crc32_update(uint32_t crc, const void* data, size_t size) {
  static const auto table = [] {
    std::array<uint32_t, 256> t{};
    for (uint32_t i = 0; i < 256; ++i) {
      uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  const auto* p = static_cast<const uint8_t*>(data);
  crc = ~crc;
  for (size_t i = 0; i < size; ++i) crc = table[(crc ^ p[i]) & 0xFF] ^ (crc >> 8);
  return ~crc;
}

bool McapWriter::open(const std::string& path, std::string* error) {
  path_ = path;
  error_.clear();
  offset_ = 0;
  crc_ = 0;
  f_ = std::fopen(path.c_str(), "wb");
  if (!f_) {
    if (error) *error = "cannot open '" + path + "' for writing: " + std::strerror(errno);
    return false;
  }
  put(kMagic, 8);
  std::vector<uint8_t> b;
  put_str(b, "pelorus");
  put_str(b, "pelorus-mcap");
  record(OP_HEADER, b);
  if (failed()) {
    if (error) *error = error_;
    return false;
  }
  return true;
}

void McapWriter::put(const void* data, size_t size) {
  if (!f_ || failed() || size == 0) return;
  errno = 0;
  if (std::fwrite(data, 1, size, f_) != size) {
    error_ = "writing '" + path_ + "' failed at byte " + std::to_string(offset_) + ": " +
             std::strerror(errno ? errno : EIO);
    return;
  }
  crc_ = crc32_update(crc_, data, size);
  offset_ += size;
}

void McapWriter::record(uint8_t op, const std::vector<uint8_t>& body) {
  if (!f_) return;
  std::vector<uint8_t> h;
  h.push_back(op);
  put_u64(h, body.size());
  put(h.data(), h.size());
  put(body.data(), body.size());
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

bool McapWriter::write_message(uint16_t channel, uint32_t sequence, uint64_t log_time,
                               uint64_t publish_time, const uint8_t* data, size_t size) {
  if (!f_) return false;
  std::vector<uint8_t> h;
  h.reserve(9 + 22);
  h.push_back(OP_MESSAGE);
  put_u64(h, 22 + size);
  put_u16(h, channel);
  put_u32(h, sequence);
  put_u64(h, log_time);
  put_u64(h, publish_time);
  put(h.data(), h.size());
  put(data, size);
  return !failed();
}

bool McapWriter::close() {
  if (!f_) return !failed();
  std::vector<uint8_t> b;
  put_u32(b, crc_);  // data section CRC: every byte from the magic up to this record
  record(OP_DATA_END, b);
  b.clear();
  put_u64(b, 0);  // no summary section
  put_u64(b, 0);
  put_u32(b, 0);
  record(OP_FOOTER, b);
  put(kMagic, 8);
  // Buffered bytes reach the device only now: a full disk shows here.
  errno = 0;
  if (std::fflush(f_) != 0 && !failed())
    error_ = "writing '" + path_ + "' failed: " + std::strerror(errno ? errno : EIO);
  errno = 0;
  if (std::fclose(f_) != 0 && !failed())
    error_ = "closing '" + path_ + "' failed: " + std::strerror(errno ? errno : EIO);
  f_ = nullptr;
  return !failed();
}

bool McapReader::open(const std::string& path, std::string* error) {
  path_ = path;
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    if (error) *error = "'" + path + "' is a directory, not an MCAP file";
    return false;
  }
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    if (error) *error = "cannot open '" + path + "': " + std::strerror(errno ? errno : ENOENT);
    return false;
  }
  bytes_.assign(std::istreambuf_iterator<char>(in), {});
  if (in.bad()) {
    if (error) *error = "cannot read '" + path + "': " + std::strerror(errno ? errno : EIO);
    return false;
  }
  if (bytes_.size() < 8 || std::memcmp(bytes_.data(), kMagic, 8) != 0) {
    if (error) *error = "'" + path + "' is not an MCAP file (bad magic)";
    return false;
  }
  return true;
}

bool McapReader::open_memory(std::vector<uint8_t> bytes, std::string* error) {
  path_ = "(memory)";
  bytes_ = std::move(bytes);
  if (bytes_.size() < 8 || std::memcmp(bytes_.data(), kMagic, 8) != 0) {
    if (error) *error = "not an MCAP file (bad magic)";
    bytes_.clear();
    return false;
  }
  return true;
}

bool McapReader::for_each(const std::function<void(const McapMessage&)>& fn, std::string* error) {
  integrity_ = McapIntegrity{};
  if (bytes_.size() < 8) {
    if (error) *error = "not an open MCAP file";
    return false;
  }
  Cursor c{bytes_.data() + 8, bytes_.data() + bytes_.size()};
  bool data_end = false;
  // Damage: fatal unless recovering, when it ends the pass and says what is missing.
  auto damaged = [&](const std::string& what) {
    integrity_.end_of_data = uint64_t(c.p - bytes_.data());
    if (recover_) {
      integrity_.missing = what;
      return true;
    }
    if (error) *error = what;
    return false;
  };
  const std::string unfinished =
      " (no DataEnd/Footer: the recording did not finish; `pelorus export --list` shows what "
      "is readable, `--recover` exports it)";
  while (c.p < c.end) {
    const uint64_t at = uint64_t(c.p - bytes_.data());
    if (c.end - c.p == 8 && std::memcmp(c.p, kMagic, 8) == 0) {
      integrity_.complete = data_end;
      integrity_.end_of_data = at;
      if (!data_end) return damaged("the file has no DataEnd record before its closing magic");
      return true;
    }
    uint8_t op = uint8_t(c.get(1));
    uint64_t len = c.get(8);
    if (!c.ok || uint64_t(c.end - c.p) < len) {
      c.p = bytes_.data() + at;
      return damaged("truncated record at byte " + std::to_string(at) + " of " +
                     std::to_string(bytes_.size()) + unfinished);
    }
    Cursor r{c.p, c.p + len};
    switch (op) {
      case OP_SCHEMA: {
        McapSchemaRec s;
        s.id = uint16_t(r.get(2));
        s.name = r.str();
        s.encoding = r.str();
        s.data = r.str();
        if (r.ok) schemas_[s.id] = s;
        break;
      }
      case OP_CHANNEL: {
        McapChannel ch;
        ch.id = uint16_t(r.get(2));
        ch.schema_id = uint16_t(r.get(2));
        ch.topic = r.str();
        ch.encoding = r.str();
        ch.metadata = r.map();
        if (r.ok) channels_[ch.id] = ch;
        break;
      }
      case OP_METADATA: {
        std::string name = r.str();
        auto m = r.map();
        if (r.ok) metadata_[name] = m;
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
        if (r.ok && !channels_.count(m.channel)) integrity_.orphan_messages++;
        if (r.ok) fn(m);
        break;
      }
      case OP_DATA_END: {
        uint32_t stored = uint32_t(r.get(4));
        if (!r.ok) break;
        data_end = true;
        if (stored != 0) {
          uint32_t computed = crc32_update(0, bytes_.data(), size_t(at));
          if (computed != stored) {
            char b[96];
            std::snprintf(b, sizeof b, " (stored %08x, computed %08x)", stored, computed);
            c.p = bytes_.data() + at;
            return damaged("data section CRC mismatch" + std::string(b) +
                           ": the file is damaged somewhere before byte " + std::to_string(at));
          }
          integrity_.crc_checked = true;
        }
        break;
      }
      case OP_FOOTER:
        integrity_.complete = data_end;
        integrity_.end_of_data = at;
        if (!data_end) return damaged("the file has a Footer but no DataEnd record");
        return true;
      default:
        break;
    }
    if (!r.ok) {
      c.p = bytes_.data() + at;
      return damaged("malformed record at byte " + std::to_string(at) + " (opcode " +
                     std::to_string(op) + ")");
    }
    c.p += len;
  }
  return damaged("the file ends at byte " + std::to_string(bytes_.size()) + " without a Footer" +
                 unfinished);
}

}  // namespace pelorus::host
