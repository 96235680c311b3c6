#include "mcap.hpp"

#include <lz4frame.h>
#include <zstd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>

namespace pelorus::host {
namespace {

const uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};
enum : uint8_t {
  OP_HEADER = 0x01,
  OP_FOOTER = 0x02,
  OP_SCHEMA = 0x03,
  OP_CHANNEL = 0x04,
  OP_MESSAGE = 0x05,
  OP_CHUNK = 0x06,
  OP_MESSAGE_INDEX = 0x07,
  OP_CHUNK_INDEX = 0x08,
  OP_STATISTICS = 0x0B,
  OP_METADATA = 0x0C,
  OP_METADATA_INDEX = 0x0D,
  OP_SUMMARY_OFFSET = 0x0E,
  OP_DATA_END = 0x0F
};
// zstd's own default: a good ratio at a speed far above what a run records.
constexpr int kZstdLevel = 3;
// A chunk claiming more than this is refused rather than allocated (hostile files).
constexpr uint64_t kMaxChunkBytes = uint64_t(1) << 30;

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

// Compresses `in` as a Chunk's records; false (error set) if the library fails.
bool compress(McapCompression c, const std::vector<uint8_t>& in, std::vector<uint8_t>& out,
              std::string* error) {
  if (c == McapCompression::Zstd) {
    out.resize(ZSTD_compressBound(in.size()));
    size_t n = ZSTD_compress(out.data(), out.size(), in.data(), in.size(), kZstdLevel);
    if (ZSTD_isError(n)) {
      *error = std::string("zstd compression failed: ") + ZSTD_getErrorName(n);
      return false;
    }
    out.resize(n);
    return true;
  }
  LZ4F_preferences_t prefs{};
  prefs.frameInfo.contentSize = in.size();
  out.resize(LZ4F_compressFrameBound(in.size(), &prefs));
  size_t n = LZ4F_compressFrame(out.data(), out.size(), in.data(), in.size(), &prefs);
  if (LZ4F_isError(n)) {
    *error = std::string("lz4 compression failed: ") + LZ4F_getErrorName(n);
    return false;
  }
  out.resize(n);
  return true;
}

// Decompresses a chunk's records into exactly `size` bytes; the error says why not.
bool decompress(const std::string& compression, const uint8_t* in, size_t n, uint8_t* out,
                size_t size, std::string* error) {
  if (compression == "zstd") {
    size_t got = ZSTD_decompress(out, size, in, n);
    if (ZSTD_isError(got)) {
      *error = std::string("zstd: ") + ZSTD_getErrorName(got);
      return false;
    }
    if (got != size) {
      *error = "zstd: " + std::to_string(got) + " bytes instead of " + std::to_string(size);
      return false;
    }
    return true;
  }
  if (compression == "lz4") {
    LZ4F_dctx* ctx = nullptr;
    if (LZ4F_isError(LZ4F_createDecompressionContext(&ctx, LZ4F_VERSION))) {
      *error = "lz4: cannot create a decompression context";
      return false;
    }
    std::unique_ptr<LZ4F_dctx, decltype(&LZ4F_freeDecompressionContext)> guard(
        ctx, &LZ4F_freeDecompressionContext);
    size_t in_pos = 0, out_pos = 0;
    while (in_pos < n) {
      size_t src = n - in_pos, dst = size - out_pos;
      size_t r = LZ4F_decompress(ctx, out + out_pos, &dst, in + in_pos, &src, nullptr);
      if (LZ4F_isError(r)) {
        *error = std::string("lz4: ") + LZ4F_getErrorName(r);
        return false;
      }
      in_pos += src;
      out_pos += dst;
      if (r == 0) break;  // end of frame
      if (src == 0 && dst == 0) {
        *error = "lz4: the frame is truncated";
        return false;
      }
    }
    if (out_pos != size) {
      *error = "lz4: " + std::to_string(out_pos) + " bytes instead of " + std::to_string(size);
      return false;
    }
    return true;
  }
  *error = "unsupported compression '" + compression + "' (this host reads none, lz4, zstd)";
  return false;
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

bool parse_mcap_compression(const std::string& text, McapCompression* out) {
  if (text == "none")
    *out = McapCompression::None;
  else if (text == "lz4")
    *out = McapCompression::Lz4;
  else if (text == "zstd")
    *out = McapCompression::Zstd;
  else
    return false;
  return true;
}

const char* mcap_compression_name(McapCompression c) {
  switch (c) {
    case McapCompression::Lz4:
      return "lz4";
    case McapCompression::Zstd:
      return "zstd";
    case McapCompression::None:
      break;
  }
  return "";
}

bool McapWriter::open(const std::string& path, std::string* error,
                      const McapWriterOptions& options) {
  path_ = path;
  options_ = options;
  if (options_.chunk_size == 0) options_.chunk_size = 1;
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
  if (in_summary_)
    summary_crc_ = crc32_update(summary_crc_, data, size);
  else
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
  // Definitions stay outside chunks, ahead of the messages that use them, so that
  // a reader of a damaged file (or a streaming reader) knows every channel.
  flush_chunk();
  record(OP_SCHEMA, b);
  schema_records_.push_back(std::move(b));
  stats_.schemas++;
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
  flush_chunk();
  record(OP_CHANNEL, b);
  channel_records_.push_back(std::move(b));
  stats_.channels++;
  return id;
}

void McapWriter::add_metadata(const std::string& name,
                              const std::map<std::string, std::string>& kv) {
  std::vector<uint8_t> b;
  put_str(b, name);
  put_map(b, kv);
  flush_chunk();
  const uint64_t at = offset_;
  record(OP_METADATA, b);
  std::vector<uint8_t> ix;
  put_u64(ix, at);
  put_u64(ix, offset_ - at);
  put_str(ix, name);
  metadata_index_.push_back(std::move(ix));
  stats_.metadata++;
}

bool McapWriter::write_message(uint16_t channel, uint32_t sequence, uint64_t log_time,
                               uint64_t publish_time, const uint8_t* data, size_t size) {
  if (!f_) return false;
  if (failed()) return false;
  if (chunk_.empty()) {
    chunk_start_time_ = log_time;
    chunk_end_time_ = log_time;
  }
  chunk_start_time_ = std::min(chunk_start_time_, log_time);
  chunk_end_time_ = std::max(chunk_end_time_, log_time);
  chunk_index_[channel].emplace_back(log_time, chunk_.size());
  chunk_.push_back(OP_MESSAGE);
  put_u64(chunk_, 22 + size);
  put_u16(chunk_, channel);
  put_u32(chunk_, sequence);
  put_u64(chunk_, log_time);
  put_u64(chunk_, publish_time);
  if (size) chunk_.insert(chunk_.end(), data, data + size);
  stats_.messages++;
  channel_counts_[channel]++;
  message_start_ = std::min(message_start_, log_time);
  message_end_ = std::max(message_end_, log_time);
  if (chunk_.size() >= options_.chunk_size) flush_chunk();
  return !failed();
}

// Chunk, then its MessageIndex records (one per channel, in channel order); the
// ChunkIndex that points at both goes to the summary section.
void McapWriter::flush_chunk() {
  if (!f_ || chunk_.empty()) return;
  const uint32_t crc = crc32_update(0, chunk_.data(), chunk_.size());
  std::vector<uint8_t> packed;
  const std::vector<uint8_t>* records = &chunk_;
  if (options_.compression != McapCompression::None) {
    std::string e;
    if (!compress(options_.compression, chunk_, packed, &e)) {
      if (!failed()) error_ = "recording '" + path_ + "': " + e;
      chunk_.clear();
      chunk_index_.clear();
      return;
    }
    records = &packed;
  }
  const std::string comp = mcap_compression_name(options_.compression);
  std::vector<uint8_t> head;
  put_u64(head, chunk_start_time_);
  put_u64(head, chunk_end_time_);
  put_u64(head, chunk_.size());
  put_u32(head, crc);
  put_str(head, comp);
  put_u64(head, records->size());
  const uint64_t chunk_start = offset_;
  std::vector<uint8_t> h;
  h.push_back(OP_CHUNK);
  put_u64(h, head.size() + records->size());
  put(h.data(), h.size());
  put(head.data(), head.size());
  put(records->data(), records->size());
  const uint64_t chunk_length = offset_ - chunk_start;
  std::map<uint16_t, uint64_t> index_offsets;
  const uint64_t index_start = offset_;
  for (const auto& [channel, entries] : chunk_index_) {
    std::vector<uint8_t> b;
    put_u16(b, channel);
    put_u32(b, uint32_t(entries.size() * 16));
    for (const auto& [t, o] : entries) {
      put_u64(b, t);
      put_u64(b, o);
    }
    index_offsets[channel] = offset_;
    record(OP_MESSAGE_INDEX, b);
  }
  std::vector<uint8_t> ix;
  put_u64(ix, chunk_start_time_);
  put_u64(ix, chunk_end_time_);
  put_u64(ix, chunk_start);
  put_u64(ix, chunk_length);
  put_u32(ix, uint32_t(index_offsets.size() * 10));
  for (const auto& [channel, o] : index_offsets) {
    put_u16(ix, channel);
    put_u64(ix, o);
  }
  put_u64(ix, offset_ - index_start);
  put_str(ix, comp);
  put_u64(ix, records->size());
  put_u64(ix, chunk_.size());
  chunk_indexes_.push_back(std::move(ix));
  stats_.chunks++;
  chunk_.clear();
  chunk_index_.clear();
}

// Summary section: definitions, statistics and indexes in groups, then one
// SummaryOffset per group, so that a reader seeks without scanning the data.
uint64_t McapWriter::write_summary() {
  struct Group {
    uint8_t op;
    uint64_t start, length;
  };
  std::vector<Group> groups;
  auto group = [&](uint8_t op, const std::vector<std::vector<uint8_t>>& bodies) {
    if (bodies.empty()) return;
    const uint64_t at = offset_;
    for (const auto& b : bodies) record(op, b);
    groups.push_back({op, at, offset_ - at});
  };
  group(OP_SCHEMA, schema_records_);
  group(OP_CHANNEL, channel_records_);
  std::vector<uint8_t> st;
  put_u64(st, stats_.messages);
  put_u16(st, uint16_t(stats_.schemas));
  put_u32(st, stats_.channels);
  put_u32(st, 0);  // attachments
  put_u32(st, stats_.metadata);
  put_u32(st, stats_.chunks);
  put_u64(st, stats_.messages ? message_start_ : 0);
  put_u64(st, stats_.messages ? message_end_ : 0);
  put_u32(st, uint32_t(channel_counts_.size() * 10));
  for (const auto& [channel, n] : channel_counts_) {
    put_u16(st, channel);
    put_u64(st, n);
  }
  group(OP_STATISTICS, {st});
  group(OP_METADATA_INDEX, metadata_index_);
  group(OP_CHUNK_INDEX, chunk_indexes_);
  const uint64_t offsets_start = offset_;
  for (const auto& g : groups) {
    std::vector<uint8_t> b;
    b.push_back(g.op);
    put_u64(b, g.start);
    put_u64(b, g.length);
    record(OP_SUMMARY_OFFSET, b);
  }
  return offsets_start;
}

bool McapWriter::close() {
  if (!f_) return !failed();
  flush_chunk();
  std::vector<uint8_t> b;
  put_u32(b, crc_);  // data section CRC: every byte from the magic up to this record
  record(OP_DATA_END, b);
  const uint64_t summary_start = offset_;
  in_summary_ = true;
  summary_crc_ = 0;
  const uint64_t summary_offset_start = write_summary();
  // The Footer's CRC covers the summary section and the Footer up to the CRC field.
  std::vector<uint8_t> foot;
  foot.push_back(OP_FOOTER);
  put_u64(foot, 20);
  put_u64(foot, summary_start);
  put_u64(foot, summary_offset_start);
  put(foot.data(), foot.size());
  std::vector<uint8_t> crc;
  put_u32(crc, summary_crc_);
  put(crc.data(), crc.size());
  in_summary_ = false;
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

// One pass of for_each: the cursor over the file, what has been seen so far and
// how damage is reported. Each record kind is read by a part of its own.
struct McapReader::Pass {
  McapReader& r;
  const std::function<void(const McapMessage&)>& fn;
  std::string* error;
  Cursor c;
  bool data_end = false;
  bool data_crc_done = false;  // checked from the Footer before the pass
  uint64_t record_at = 0;      // file byte of the record being read
  static constexpr const char* kUnfinished =
      " (no DataEnd/Footer: the recording did not finish; `pelorus export --list` shows what "
      "is readable, `--recover` exports it)";

  Pass(McapReader& reader, const std::function<void(const McapMessage&)>& f, std::string* e)
      : r(reader),
        fn(f),
        error(e),
        c{reader.bytes_.data() + 8, reader.bytes_.data() + reader.bytes_.size()} {}

  const uint8_t* base() const { return r.bytes_.data(); }

  // Damage at the record being read: fatal unless recovering, when it ends the
  // pass and says what is missing.
  bool damaged(const std::string& what) {
    c.p = base() + record_at;
    r.integrity_.end_of_data = record_at;
    if (r.recover_) {
      r.integrity_.missing = what;
      return true;
    }
    if (error) *error = what;
    return false;
  }

  static std::string crc_text(uint32_t stored, uint32_t computed) {
    char b[96];
    std::snprintf(b, sizeof b, " (stored %08x, computed %08x)", stored, computed);
    return b;
  }

  // A complete file names its DataEnd from the Footer: check the data section CRC
  // before anything is delivered or decompressed, so that damage anywhere is reported
  // as such (recovery reads on up to the damage instead). False on a mismatch.
  bool check_data_crc_first() {
    const auto& bytes = r.bytes_;
    if (r.recover_ || bytes.size() < 8 + 13 + 29 + 8 ||
        std::memcmp(bytes.data() + bytes.size() - 8, kMagic, 8) != 0)
      return true;
    const size_t foot = bytes.size() - 8 - 29;
    Cursor f{bytes.data() + foot, bytes.data() + bytes.size() - 8};
    const uint64_t op = f.get(1), len = f.get(8), summary_start = f.get(8);
    const bool plausible = summary_start == 0 || (summary_start >= 8 + 13 && summary_start <= foot);
    const uint64_t de = !plausible ? 0 : summary_start ? summary_start - 13 : foot - 13;
    if (!f.ok || !plausible || op != OP_FOOTER || len != 20 || de < 8 || de + 13 > foot ||
        bytes[de] != OP_DATA_END)
      return true;
    Cursor d{bytes.data() + de + 1, bytes.data() + de + 13};
    const uint64_t dlen = d.get(8);
    const uint32_t stored = uint32_t(d.get(4));
    if (!d.ok || dlen != 4 || stored == 0) return true;
    const uint32_t computed = crc32_update(0, bytes.data(), size_t(de));
    if (computed != stored) {
      r.integrity_.end_of_data = de;
      if (error)
        *error = "data section CRC mismatch" + crc_text(stored, computed) +
                 ": the file is damaged somewhere before byte " + std::to_string(de);
      return false;
    }
    data_crc_done = true;
    return true;
  }

  // Records that may appear both in the data section and inside a chunk. `chunk_at`
  // is the offset of the record in its chunk's records (UINT64_MAX outside a chunk).
  void content(uint8_t op, Cursor& rc, uint64_t chunk_at) {
    switch (op) {
      case OP_SCHEMA: {
        McapSchemaRec s;
        s.id = uint16_t(rc.get(2));
        s.name = rc.str();
        s.encoding = rc.str();
        s.data = rc.str();
        if (rc.ok) r.schemas_[s.id] = s;
        break;
      }
      case OP_CHANNEL: {
        McapChannel ch;
        ch.id = uint16_t(rc.get(2));
        ch.schema_id = uint16_t(rc.get(2));
        ch.topic = rc.str();
        ch.encoding = rc.str();
        ch.metadata = rc.map();
        if (rc.ok) r.channels_[ch.id] = ch;
        break;
      }
      case OP_MESSAGE: {
        McapMessage m;
        m.channel = uint16_t(rc.get(2));
        m.sequence = uint32_t(rc.get(4));
        m.log_time = rc.get(8);
        m.publish_time = rc.get(8);
        m.data = rc.p;
        m.size = size_t(rc.end - rc.p);
        m.file_offset = record_at;
        m.chunk_offset = chunk_at;
        if (rc.ok && !r.channels_.count(m.channel)) r.integrity_.orphan_messages++;
        if (rc.ok) fn(m);
        break;
      }
      default:
        break;
    }
  }

  // Decompresses (or points at) a chunk's records and checks their size and CRC.
  // Returns the records; nullptr for a chunk that is skipped (a malformed head, which
  // the caller reports from rc.ok) or damaged (`stop` set, `result` says how).
  const uint8_t* chunk_records(Cursor& rc, std::unique_ptr<uint8_t[]>& owned, uint64_t& usize,
                               std::string& comp, uint64_t& clen, bool& stop, bool& result) {
    rc.get(8);  // message start and end time: the messages carry their own
    rc.get(8);
    usize = rc.get(8);
    const uint32_t ucrc = uint32_t(rc.get(4));
    comp = rc.str();
    clen = rc.get(8);
    if (!rc.ok || uint64_t(rc.end - rc.p) < clen) return nullptr;
    stop = true;
    const std::string where = "chunk at byte " + std::to_string(record_at);
    if (usize > kMaxChunkBytes) {
      result = damaged(where + " claims " + std::to_string(usize) +
                       " uncompressed bytes (more than this host accepts)");
      return nullptr;
    }
    if (comp == "zstd") {  // a frame that states its size must agree before we allocate
      const unsigned long long fs = ZSTD_getFrameContentSize(rc.p, size_t(clen));
      if (fs != ZSTD_CONTENTSIZE_UNKNOWN && fs != usize) {
        result = damaged(where + ": its zstd frame holds " +
                         (fs == ZSTD_CONTENTSIZE_ERROR ? std::string("no valid size")
                                                       : std::to_string(fs) + " bytes") +
                         ", the chunk claims " + std::to_string(usize));
        return nullptr;
      }
    }
    const uint8_t* data = rc.p;
    if (!comp.empty()) {
      // Not value-initialised: a hostile size costs address space, not memory.
      owned.reset(new uint8_t[usize ? usize : 1]);
      std::string e;
      if (!decompress(comp, rc.p, size_t(clen), owned.get(), size_t(usize), &e)) {
        result = damaged(where + " cannot be decompressed: " + e);
        return nullptr;
      }
      data = owned.get();
    } else if (usize != clen) {
      result = damaged(where + ": uncompressed size " + std::to_string(usize) +
                       " differs from its " + std::to_string(clen) + " stored bytes");
      return nullptr;
    }
    if (ucrc != 0) {
      const uint32_t computed = crc32_update(0, data, size_t(usize));
      if (computed != ucrc) {
        result =
            damaged(where + ": CRC mismatch" + crc_text(ucrc, computed) + ": the chunk is damaged");
        return nullptr;
      }
    }
    stop = false;
    return data;
  }

  // A Chunk: its records, delivered in order. Returns false to end the pass
  // (`result` then says whether the pass succeeded).
  bool chunk(Cursor& rc, bool& result) {
    std::unique_ptr<uint8_t[]> owned;
    uint64_t usize = 0, clen = 0;
    std::string comp;
    bool stop = false;
    const uint8_t* data = chunk_records(rc, owned, usize, comp, clen, stop, result);
    if (!data) return !stop;
    const std::string name = comp.empty() ? "none" : comp;
    auto& integ = r.integrity_;
    if (integ.compression.empty())
      integ.compression = name;
    else if (integ.compression != name)
      integ.compression = "mixed";
    integ.chunks++;
    const std::string where = "chunk at byte " + std::to_string(record_at);
    Cursor in{data, data + usize};
    while (in.p < in.end) {
      const uint64_t rat = uint64_t(in.p - data);
      uint8_t iop = uint8_t(in.get(1));
      uint64_t ilen = in.get(8);
      if (!in.ok || uint64_t(in.end - in.p) < ilen) {
        result = damaged(where + ": truncated record at byte " + std::to_string(rat) +
                         " of its records");
        return false;
      }
      Cursor ir{in.p, in.p + ilen};
      content(iop, ir, rat);
      if (!ir.ok) {
        result = damaged(where + ": malformed record at byte " + std::to_string(rat) +
                         " of its records (opcode " + std::to_string(iop) + ")");
        return false;
      }
      in.p += ilen;
    }
    rc.p += clen;
    return true;
  }

  // DataEnd: the data section CRC (unless checked before the pass). False on a mismatch.
  bool data_end_record(Cursor& rc, bool& result) {
    const uint32_t stored = uint32_t(rc.get(4));
    if (!rc.ok) return true;
    data_end = true;
    if (stored == 0) return true;
    const uint32_t computed = data_crc_done ? stored : crc32_update(0, base(), size_t(record_at));
    if (computed != stored) {
      result = damaged("data section CRC mismatch" + crc_text(stored, computed) +
                       ": the file is damaged somewhere before byte " + std::to_string(record_at));
      return false;
    }
    r.integrity_.crc_checked = true;
    return true;
  }

  // Footer: the end of the pass; checks the summary section CRC.
  bool footer(Cursor& rc) {
    auto& integ = r.integrity_;
    integ.complete = data_end;
    integ.end_of_data = record_at;
    if (!data_end) return damaged("the file has a Footer but no DataEnd record");
    const uint64_t summary_start = rc.get(8);
    rc.get(8);
    const uint32_t stored = uint32_t(rc.get(4));
    if (!rc.ok || stored == 0 || summary_start == 0) return true;
    // Covers the summary section and the Footer up to its CRC field.
    const uint64_t end = record_at + 1 + 8 + 16;
    const uint32_t computed = summary_start <= record_at ? crc32_update(0, base() + summary_start,
                                                                        size_t(end - summary_start))
                                                         : ~stored;
    if (computed != stored) {
      integ.complete = false;
      return damaged("summary section CRC mismatch" + crc_text(stored, computed) +
                     ": the file is damaged between byte " + std::to_string(summary_start) +
                     " and its Footer");
    }
    integ.summary_checked = true;
    return true;
  }

  // One top-level record at c.p. Returns false to end the pass (`result` says how).
  bool record(bool& result) {
    record_at = uint64_t(c.p - base());
    if (c.end - c.p == 8 && std::memcmp(c.p, kMagic, 8) == 0) {
      r.integrity_.complete = data_end;
      r.integrity_.end_of_data = record_at;
      result = data_end || damaged("the file has no DataEnd record before its closing magic");
      return false;
    }
    const uint8_t op = uint8_t(c.get(1));
    const uint64_t len = c.get(8);
    if (!c.ok || uint64_t(c.end - c.p) < len) {
      result = damaged("truncated record at byte " + std::to_string(record_at) + " of " +
                       std::to_string(r.bytes_.size()) + kUnfinished);
      return false;
    }
    Cursor rc{c.p, c.p + len};
    switch (op) {
      case OP_SCHEMA:
      case OP_CHANNEL:
      case OP_MESSAGE:
        // The summary section repeats the definitions; messages never appear there.
        if (!data_end || op != OP_MESSAGE) content(op, rc, UINT64_MAX);
        break;
      case OP_METADATA: {
        std::string name = rc.str();
        auto m = rc.map();
        if (rc.ok) r.metadata_[name] = m;
        break;
      }
      case OP_CHUNK:
        if (!chunk(rc, result)) return false;
        break;
      case OP_DATA_END:
        if (!data_end_record(rc, result)) return false;
        break;
      case OP_FOOTER:
        result = footer(rc);
        return false;
      default:
        break;
    }
    if (!rc.ok) {
      result = damaged("malformed record at byte " + std::to_string(record_at) + " (opcode " +
                       std::to_string(op) + ")");
      return false;
    }
    c.p += len;
    return true;
  }
};

bool McapReader::for_each(const std::function<void(const McapMessage&)>& fn, std::string* error) {
  integrity_ = McapIntegrity{};
  if (bytes_.size() < 8) {
    if (error) *error = "not an open MCAP file";
    return false;
  }
  Pass pass(*this, fn, error);
  if (!pass.check_data_crc_first()) return false;
  bool result = true;
  while (pass.c.p < pass.c.end)
    if (!pass.record(result)) return result;
  pass.record_at = bytes_.size();
  return pass.damaged("the file ends at byte " + std::to_string(bytes_.size()) +
                      " without a Footer" + Pass::kUnfinished);
}

}  // namespace pelorus::host
