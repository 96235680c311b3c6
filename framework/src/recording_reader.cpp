// The SDK's typed recording reader (pelorus/sdk/recording.hpp) on the host's
// MCAP reader and message serialisation: one implementation of both.
#include <algorithm>
#include <cstdlib>
#include <map>
#include <pelorus/sdk/recording.hpp>
#include <utility>

#include "mcap.hpp"
#include "schema.hpp"

namespace pelorus {

RecordingError::RecordingError(const std::string& file, uint64_t offset, const std::string& why)
    : std::runtime_error(file + ": " + why), file_(file), offset_(offset) {}

namespace {

struct Subscription {
  host::Schema schema;  // as the subscriber compiled it
  std::string topic;    // explicit choice, or empty: by schema
  std::string port;     // where several channels carry the schema: the one on this port
  RecordingReader::RawCallback fn;
  int channel = -1;  // the channel it reads, once a message arrived
  int chosen = -1;   // by schema: the channel chosen among the defined ones
};

// "/node/port" -> "port".
std::string port_of(const std::string& topic) {
  return topic.substr(topic.rfind('/') + 1);
}

// Why `rec` (a layout stored in the recording) cannot be read as `want`, or "".
// A producer of a newer minor may append fields and grow span items; the fields
// the reader knows must keep their place and type.
std::string field_mismatch(const std::vector<host::Field>& want,
                           const std::vector<host::Field>& rec, const std::string& prefix) {
  for (const auto& f : want) {
    const host::Field* g = nullptr;
    for (const auto& x : rec)
      if (x.name == f.name) g = &x;
    if (!g) return "field '" + prefix + f.name + "' is not in the recorded layout";
    if (g->offset != f.offset || g->type != f.type || g->count != f.count || g->array != f.array)
      return "field '" + prefix + f.name + "' is recorded as " + host::field_type_name(g->type) +
             (g->array ? "[]" : "") + "x" + std::to_string(g->count) + " @" +
             std::to_string(g->offset) + ", this reader expects " + host::field_type_name(f.type) +
             (f.array ? "[]" : "") + "x" + std::to_string(f.count) + " @" +
             std::to_string(f.offset);
  }
  return "";
}

std::string layout_mismatch(const host::Schema& want, const host::Schema& rec) {
  if (rec.size < want.size)
    return "the recorded struct has " + std::to_string(rec.size) + " bytes, this reader's " +
           std::to_string(want.size);
  std::string why = field_mismatch(want.fields, rec.fields, "");
  if (!why.empty()) return why;
  for (const auto& sp : want.spans) {
    const host::SpanInfo* g = nullptr;
    for (const auto& x : rec.spans)
      if (x.name == sp.name) g = &x;
    if (!g || g->offset != sp.offset) return "span '" + sp.name + "' is not where it was";
    why = field_mismatch(sp.item_fields, g->item_fields, sp.name + ".");
    if (!why.empty()) return why;
  }
  return "";
}

}  // namespace

struct RecordingReader::Impl {
  std::string path;
  host::McapReader mcap;
  std::vector<Subscription> subs;
  std::vector<RecordedChannel> channels;
  std::map<uint16_t, size_t> channel_index;       // id -> channels[i]
  std::map<uint16_t, std::vector<size_t>> takes;  // id -> subscriptions reading it
  host::MessageBuffer buf;

  [[noreturn]] void fail(uint64_t offset, const std::string& why) const {
    throw RecordingError(path, offset, why);
  }

  // The channel `id` as the recording defines it (added on its first message).
  RecordedChannel& channel(uint16_t id) {
    auto it = channel_index.find(id);
    if (it != channel_index.end()) return channels[it->second];
    RecordedChannel ch;
    ch.id = id;
    const auto& defs = mcap.channels();
    auto d = defs.find(id);
    if (d != defs.end()) {
      ch.topic = d->second.topic;
      ch.encoding = d->second.encoding;
      auto s = mcap.schemas().find(d->second.schema_id);
      if (s != mcap.schemas().end()) {
        const std::string& name = s->second.name;
        const size_t slash = name.rfind('/');
        ch.schema = name.substr(0, slash);
        if (slash != std::string::npos)
          ch.version = uint32_t(std::strtoul(name.c_str() + slash + 1, nullptr, 10));
      }
    }
    channel_index[id] = channels.size();
    channels.push_back(ch);
    return channels.back();
  }

  // The recorded layout of a channel's schema must hold the subscriber's struct.
  void check_layout(const RecordedChannel& ch, const Subscription& s, uint64_t at) const {
    const std::string what =
        "topic " + ch.topic + " (" + ch.schema + "/" + std::to_string(ch.version) + ")";
    if (ch.version != s.schema.version)
      fail(at, what + ": this reader reads version " + std::to_string(s.schema.version) +
                   " (at byte " + std::to_string(at) + ")");
    const auto& defs = mcap.channels();
    const auto& stored = mcap.schemas().at(defs.at(ch.id).schema_id);
    host::Schema rec;
    std::string why;
    if (!host::parse_schema_description(stored.data, rec, &why))
      fail(at, what + ": the stored layout is unreadable: " + why);
    why = layout_mismatch(s.schema, rec);
    if (!why.empty()) fail(at, what + ": " + why);
  }

  // Which subscriptions read channel `ch` (decided on its first message).
  std::vector<size_t> bind(const RecordedChannel& ch, uint64_t at) {
    std::vector<size_t> out;
    if (ch.encoding != "pelorus-c") return out;  // host events (JSON), no struct
    for (size_t i = 0; i < subs.size(); ++i) {
      Subscription& s = subs[i];
      if (!s.topic.empty()) {
        if (ch.topic != s.topic) continue;
        if (ch.schema != s.schema.name)
          fail(at, "topic " + ch.topic + " carries " + ch.schema + ", not " + s.schema.name +
                       " (at byte " + std::to_string(at) + ")");
      } else if (ch.schema != s.schema.name) {
        continue;
      } else {
        if (s.chosen < 0) s.chosen = choose(s);
        if (s.chosen != ch.id) continue;
      }
      check_layout(ch, s, at);
      s.channel = ch.id;
      out.push_back(i);
    }
    return out;
  }

  // The one defined channel carrying the subscription's schema (narrowed to its
  // port where several do); throws naming them if there is no single one.
  int choose(const Subscription& s) const {
    std::vector<const host::McapChannel*> all, on_port;
    for (const auto& [id, c] : mcap.channels()) {
      if (c.encoding != "pelorus-c") continue;
      auto d = mcap.schemas().find(c.schema_id);
      if (d == mcap.schemas().end()) continue;
      if (d->second.name.substr(0, d->second.name.rfind('/')) != s.schema.name) continue;
      all.push_back(&c);
      if (port_of(c.topic) == s.port) on_port.push_back(&c);
    }
    if (all.size() == 1) return all[0]->id;
    if (on_port.size() == 1) return on_port[0]->id;
    std::string topics;
    for (const auto* c : all) topics += (topics.empty() ? "" : ", ") + c->topic;
    fail(
        RecordingError::kNoOffset,
        "several channels carry " + s.schema.name + " (" + topics + ")" +
            (s.port.empty() ? ""
                            : ", " + std::to_string(on_port.size()) + " on port '" + s.port + "'") +
            ": name the one to read");
  }

  void deliver(const host::McapMessage& m) {
    RecordedChannel& ch = channel(m.channel);
    ch.messages++;
    auto it = takes.find(m.channel);
    if (it == takes.end()) it = takes.emplace(m.channel, bind(ch, m.file_offset)).first;
    if (it->second.empty()) return;
    MessageInfo info;
    info.channel = &ch;
    info.log_time_ns = m.log_time;
    info.sequence = m.sequence;
    info.offset = m.file_offset;
    for (size_t i : it->second) {
      const Subscription& s = subs[i];
      std::string why;
      if (!host::deserialise(s.schema, m.data, m.size, buf, &why)) {
        std::string where = "message " + std::to_string(m.sequence) + " of " + ch.topic +
                            " at byte " + std::to_string(m.file_offset);
        if (m.chunk_offset != UINT64_MAX)
          where = "message " + std::to_string(m.sequence) + " of " + ch.topic +
                  " in the chunk at byte " + std::to_string(m.file_offset) + " (byte " +
                  std::to_string(m.chunk_offset) + " of its records)";
        fail(m.file_offset, where + ": " + why);
      }
      s.fn(buf.view(), info);
    }
  }
};

RecordingReader::RecordingReader(const std::string& path) : impl_(std::make_unique<Impl>()) {
  impl_->path = path;
  std::string why;
  if (!impl_->mcap.open(path, &why)) throw RecordingError(path, RecordingError::kNoOffset, why);
}

RecordingReader::~RecordingReader() = default;
RecordingReader::RecordingReader(RecordingReader&&) noexcept = default;
RecordingReader& RecordingReader::operator=(RecordingReader&&) noexcept = default;

size_t RecordingReader::subscribe_schema(const pel_schema_descriptor_t* descriptor,
                                         const std::string& topic, RawCallback fn,
                                         const std::string& port) {
  Subscription s;
  const std::string why = host::schema_from_descriptor(descriptor, s.schema);
  if (!why.empty()) throw RecordingError(impl_->path, RecordingError::kNoOffset, why);
  s.topic = topic;
  s.port = port;
  s.fn = std::move(fn);
  impl_->subs.push_back(std::move(s));
  return impl_->subs.size() - 1;
}

void RecordingReader::read() {
  Impl& r = *impl_;
  r.channels.clear();
  r.channel_index.clear();
  r.takes.clear();
  for (auto& s : r.subs) s.channel = s.chosen = -1;
  std::string why;
  if (!r.mcap.for_each([&](const host::McapMessage& m) { r.deliver(m); }, &why))
    r.fail(r.mcap.integrity().end_of_data, why);
  // Channels without messages are part of the recording too.
  for (const auto& [id, c] : r.mcap.channels()) r.channel(id);
  std::sort(r.channels.begin(), r.channels.end(),
            [](const RecordedChannel& a, const RecordedChannel& b) { return a.id < b.id; });
  r.channel_index.clear();
  for (size_t i = 0; i < r.channels.size(); ++i) r.channel_index[r.channels[i].id] = i;
}

const RecordedChannel* RecordingReader::selected(size_t index) const {
  const Impl& r = *impl_;
  if (index >= r.subs.size() || r.subs[index].channel < 0) return nullptr;
  return &r.channels[r.channel_index.at(uint16_t(r.subs[index].channel))];
}

const std::vector<RecordedChannel>& RecordingReader::channels() const {
  return impl_->channels;
}

const std::string& RecordingReader::path() const {
  return impl_->path;
}

}  // namespace pelorus
