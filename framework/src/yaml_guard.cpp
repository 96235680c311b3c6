#include "yaml_guard.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

namespace pelorus::host {
namespace {

struct Refused {
  std::string what;
};

std::string where(const std::string& file, const YAML::Mark& m) {
  if (m.line < 0) return file;
  return file + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

// Follows the event stream with one frame per open collection. Sizes count
// nodes as an expanded tree would have them; an alias weighs what its anchor did.
class Guard : public YAML::EventHandler {
 public:
  Guard(const std::string& file, uint64_t max_nodes) : file_(file), max_(max_nodes) {}

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t a) override { leaf(m, a, "~", true); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t a,
                const std::string& v) override {
    leaf(m, a, v, true);
  }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t a) override {
    auto it = anchors_.find(a);
    const uint64_t size = it == anchors_.end() ? 1 : it->second.size;
    if (it != anchors_.end() && !it->second.scalar && is_key()) non_scalar_key(m);
    child(m, it != anchors_.end() && it->second.scalar ? &it->second.value : nullptr, size);
  }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t a,
                       YAML::EmitterStyle::value) override {
    open(m, a, false);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t a,
                  YAML::EmitterStyle::value) override {
    open(m, a, true);
  }
  void OnMapEnd() override { close(); }

 private:
  struct Frame {
    bool map;
    YAML::anchor_t anchor;
    uint64_t size = 1;
    size_t children = 0;
    std::map<std::string, YAML::Mark> keys;
  };
  struct Anchor {
    uint64_t size;
    bool scalar;
    std::string value;
  };

  bool is_key() const {
    return !stack_.empty() && stack_.back().map && stack_.back().children % 2 == 0;
  }

  void non_scalar_key(const YAML::Mark& m) {
    throw Refused{where(file_, m) +
                  ": a mapping key must be a plain value (a name), not a list or mapping"};
  }

  void child(const YAML::Mark& m, const std::string* key_text, uint64_t size) {
    total_ += size;
    if (total_ > max_ || size > max_)
      throw Refused{where(file_, m) + ": the document expands to more than " +
                    std::to_string(max_) +
                    " YAML nodes (nested anchors/aliases?); refused to bound memory and time"};
    if (stack_.empty()) return;
    Frame& f = stack_.back();
    if (f.map && f.children % 2 == 0 && key_text) {
      auto [it, fresh] = f.keys.emplace(*key_text, m);
      if (!fresh)
        throw Refused{where(file_, m) + ": duplicate key '" + *key_text + "' (first at " +
                      std::to_string(it->second.line + 1) + ":" +
                      std::to_string(it->second.column + 1) + ")"};
    }
    f.children++;
    f.size += size;
  }

  void leaf(const YAML::Mark& m, YAML::anchor_t a, const std::string& v, bool scalar) {
    if (a) anchors_[a] = {1, scalar, v};
    child(m, &v, 1);
  }

  void open(const YAML::Mark& m, YAML::anchor_t a, bool map) {
    if (is_key()) non_scalar_key(m);
    marks_.push_back(m);
    stack_.push_back(Frame{map, a});
    if (stack_.size() > 1000) throw Refused{where(file_, m) + ": nesting deeper than 1000 levels"};
  }

  void close() {
    Frame f = std::move(stack_.back());
    stack_.pop_back();
    YAML::Mark m = marks_.back();
    marks_.pop_back();
    // The children are already in total_: add the collection itself, hand its whole
    // size to the parent.
    if (f.anchor) anchors_[f.anchor] = {f.size, false, {}};
    total_ += 1;
    if (total_ > max_)
      throw Refused{where(file_, m) + ": the document expands to more than " +
                    std::to_string(max_) + " YAML nodes"};
    if (!stack_.empty()) {
      Frame& p = stack_.back();
      p.children++;
      p.size += f.size;
    }
  }

  std::string file_;
  uint64_t max_;
  uint64_t total_ = 0;
  std::vector<Frame> stack_;
  std::vector<YAML::Mark> marks_;
  std::map<YAML::anchor_t, Anchor> anchors_;
};

}  // namespace

YamlLoad load_yaml_checked(const std::string& text, const std::string& file, YAML::Node& out,
                           std::vector<std::string>& errors, uint64_t max_nodes) {
  try {
    std::istringstream in(text);
    YAML::Parser parser(in);
    Guard guard(file, max_nodes);
    parser.HandleNextDocument(guard);
    out = YAML::Load(text);
    return YamlLoad::kOk;
  } catch (const Refused& r) {
    errors.push_back(r.what);
    return YamlLoad::kRefused;
  } catch (const YAML::Exception& e) {
    errors.push_back(where(file, e.mark) + ": YAML syntax error: " + e.msg);
  }
  return YamlLoad::kSyntaxError;
}

bool read_text_file(const std::string& path, std::string& text, std::vector<std::string>& errors,
                    uint64_t max_bytes) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    errors.push_back(path + ": cannot read file: " + std::strerror(errno));
    return false;
  }
  if (S_ISDIR(st.st_mode)) {
    errors.push_back(path + ": is a directory, expected a YAML file");
    return false;
  }
  if (S_ISREG(st.st_mode) && uint64_t(st.st_size) > max_bytes) {
    errors.push_back(path + ": file of " + std::to_string(st.st_size) +
                     " bytes is larger than the limit of " + std::to_string(max_bytes) + " bytes");
    return false;
  }
  std::ifstream f(path, std::ios::binary);
  if (!f) {
    errors.push_back(path + ": cannot read file: " + std::strerror(errno));
    return false;
  }
  std::string buf;
  char chunk[65536];
  while (f.read(chunk, sizeof chunk) || f.gcount() > 0) {
    buf.append(chunk, size_t(f.gcount()));
    if (buf.size() > max_bytes) {
      errors.push_back(path + ": larger than the limit of " + std::to_string(max_bytes) + " bytes");
      return false;
    }
  }
  if (f.bad()) {
    errors.push_back(path + ": read error: " + std::strerror(errno));
    return false;
  }
  text = std::move(buf);
  return true;
}

}  // namespace pelorus::host
