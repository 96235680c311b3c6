// A transport for the framework tests: samples go through append-only files in
// a shared folder, so that the host's distributed runs (placement, lockstep
// clock, link status) can be tested across processes without any middleware.
// Not for real use: it polls, and liveliness is "the writer's file exists and
// was written to within the lease".
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <pelorus/sdk/plugin.hpp>
#include <string>
#include <thread>
#include <vector>

namespace fs = std::filesystem;

namespace {

std::string hex(const std::string& s) {
  static const char* d = "0123456789abcdef";
  std::string o;
  for (unsigned char c : s) {
    o += d[c >> 4];
    o += d[c & 15];
  }
  return o;
}

struct Writer {
  std::string path;
  std::FILE* f = nullptr;
  std::string prefix;
};

struct Reader {
  std::string prefix;
  std::string marker;
  int64_t lease_ns = 0;
  std::map<std::string, long> offsets;  // writer file -> bytes consumed
  uint64_t lost_events = 0;
  bool was_alive = false;
};

class SpoolTransport : public pelorus::Node {
 public:
  static pelorus::PluginSpec spec() {
    return pelorus::PluginSpec("org.pelorus.test.spool_transport", PEL_KIND_TRANSPORT)
        .description("test transport through files in a shared folder")
        .param_path("dir", true, "folder shared by the processes");
  }
  using Node::Node;
  ~SpoolTransport() override { close_all(); }

  void configure() override { dir_ = param_string("dir"); }
  void activate() override {
    fs::create_directories(dir_);
    table_.struct_size = sizeof table_;
    table_.ctx = this;
    table_.open_writer = &SpoolTransport::t_open_writer;
    table_.open_reader = &SpoolTransport::t_open_reader;
    table_.write = &SpoolTransport::t_write;
    table_.take = &SpoolTransport::t_take;
    table_.wait = &SpoolTransport::t_wait;
    table_.reader_status = &SpoolTransport::t_reader_status;
    table_.writer_status = &SpoolTransport::t_writer_status;
    table_.last_error = &SpoolTransport::t_last_error;
  }
  void deactivate() override { close_all(); }
  const void* extension(const char* id) noexcept override {
    return std::string(id) == PEL_EXT_TRANSPORT ? &table_ : nullptr;
  }

 private:
  static SpoolTransport& self(const pel_transport_t* t) {
    return *static_cast<SpoolTransport*>(t->ctx);
  }
  std::string prefix(const char* topic, const char* type) const {
    return dir_ + "/" + hex(std::string(topic) + "|" + type);
  }
  static pel_status_t t_open_writer(const pel_transport_t* t, const char* topic, const char* type,
                                    const pel_qos_t*, uint32_t* id) {
    auto& s = self(t);
    Writer w;
    w.prefix = s.prefix(topic, type);
    w.path = w.prefix + ".w" + std::to_string(getpid()) + "_" + std::to_string(s.writers_.size());
    w.f = std::fopen(w.path.c_str(), "wb");
    if (!w.f) {
      s.err_ = "cannot create " + w.path;
      return PEL_ERR_RUNTIME;
    }
    *id = uint32_t(s.writers_.size());
    s.writers_.push_back(w);
    return PEL_OK;
  }
  static pel_status_t t_open_reader(const pel_transport_t* t, const char* topic, const char* type,
                                    const pel_qos_t* q, uint32_t* id) {
    auto& s = self(t);
    Reader r;
    r.prefix = s.prefix(topic, type);
    r.marker = r.prefix + ".r" + std::to_string(getpid()) + "_" + std::to_string(s.readers_.size());
    r.lease_ns = q ? q->liveliness_lease_ns : 0;
    std::FILE* f = std::fopen(r.marker.c_str(), "wb");
    if (f) std::fclose(f);
    *id = uint32_t(s.readers_.size());
    s.readers_.push_back(r);
    return PEL_OK;
  }
  static pel_status_t t_write(const pel_transport_t* t, uint32_t id, const void* data,
                              size_t size) {
    auto& s = self(t);
    if (id >= s.writers_.size() || !s.writers_[id].f) return PEL_ERR_INVALID_ARGUMENT;
    uint32_t n = uint32_t(size);
    std::FILE* f = s.writers_[id].f;
    // One buffered write per record, then flush: readers never see a torn size.
    std::vector<char> rec(sizeof n + size);
    std::memcpy(rec.data(), &n, sizeof n);
    std::memcpy(rec.data() + sizeof n, data, size);
    std::fwrite(rec.data(), 1, rec.size(), f);
    std::fflush(f);
    return PEL_OK;
  }
  std::vector<std::string> files(const std::string& prefix, const char* kind) const {
    std::vector<std::string> out;
    std::error_code ec;
    for (auto& e : fs::directory_iterator(dir_, ec)) {
      std::string p = e.path().string();
      if (p.rfind(prefix + kind, 0) == 0) out.push_back(p);
    }
    std::sort(out.begin(), out.end());
    return out;
  }
  static pel_status_t t_take(const pel_transport_t* t, uint32_t id, pel_sample_fn fn, void* user,
                             uint32_t* count) {
    auto& s = self(t);
    if (id >= s.readers_.size()) return PEL_ERR_INVALID_ARGUMENT;
    Reader& r = s.readers_[id];
    uint32_t k = 0;
    for (const auto& path : s.files(r.prefix, ".w")) {
      std::FILE* f = std::fopen(path.c_str(), "rb");
      if (!f) continue;
      long& off = r.offsets[path];
      std::fseek(f, off, SEEK_SET);
      for (;;) {
        uint32_t n = 0;
        if (std::fread(&n, sizeof n, 1, f) != 1) break;
        std::vector<char> buf(n);
        if (n && std::fread(buf.data(), 1, n, f) != n) break;  // torn: read it next time
        off += long(sizeof n + n);
        fn(user, buf.data(), n);
        ++k;
      }
      std::fclose(f);
    }
    if (count) *count = k;
    return PEL_OK;
  }
  static pel_status_t t_wait(const pel_transport_t*, int64_t timeout_ns) {
    std::this_thread::sleep_for(std::chrono::nanoseconds(std::min<int64_t>(timeout_ns, 1000000)));
    return PEL_OK;
  }
  static pel_status_t t_reader_status(const pel_transport_t* t, uint32_t id,
                                      pel_endpoint_status_t* out) {
    auto& s = self(t);
    if (id >= s.readers_.size() || !out) return PEL_ERR_INVALID_ARGUMENT;
    Reader& r = s.readers_[id];
    auto ws = s.files(r.prefix, ".w");
    uint32_t alive = 0;
    auto now = fs::file_time_type::clock::now();
    for (const auto& w : ws) {
      std::error_code ec;
      auto mt = fs::last_write_time(w, ec);
      if (ec) continue;
      if (r.lease_ns <= 0 || now - mt < std::chrono::nanoseconds(r.lease_ns)) alive++;
    }
    if (r.was_alive && alive == 0) r.lost_events++;
    r.was_alive = alive > 0;
    *out = pel_endpoint_status_t{};
    out->struct_size = sizeof *out;
    out->matched = uint32_t(ws.size());
    out->alive = alive;
    out->lost_events = r.lost_events;
    return PEL_OK;
  }
  static pel_status_t t_writer_status(const pel_transport_t* t, uint32_t id,
                                      pel_endpoint_status_t* out) {
    auto& s = self(t);
    if (id >= s.writers_.size() || !out) return PEL_ERR_INVALID_ARGUMENT;
    *out = pel_endpoint_status_t{};
    out->struct_size = sizeof *out;
    out->matched = uint32_t(s.files(s.writers_[id].prefix, ".r").size());
    out->alive = out->matched;
    return PEL_OK;
  }
  static const char* t_last_error(const pel_transport_t* t) { return self(t).err_.c_str(); }

  void close_all() {
    for (auto& w : writers_)
      if (w.f) {
        std::fclose(w.f);
        w.f = nullptr;
        std::error_code ec;
        fs::remove(w.path, ec);  // the writer is gone: readers see it unmatched
      }
    for (auto& r : readers_) {
      std::error_code ec;
      fs::remove(r.marker, ec);
    }
    writers_.clear();
    readers_.clear();
  }

  std::string dir_, err_;
  pel_transport_t table_{};
  std::vector<Writer> writers_;
  std::vector<Reader> readers_;
};

PEL_REGISTER_NODE(SpoolTransport);

}  // namespace

PEL_PLUGIN_LIBRARY();
