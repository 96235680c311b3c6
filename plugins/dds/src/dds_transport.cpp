#include "dds_transport.hpp"

#include <arpa/inet.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <pelorus/sdk/plugin.hpp>
#include <sstream>

#include "names.hpp"

namespace pelorus::dds {

namespace fdds = eprosima::fastdds::dds;
namespace frtps = eprosima::fastrtps;
using frtps::types::ReturnCode_t;

namespace {

// Sizes of the wire form: RTPS encapsulation header (CDR little-endian) then
// the IDL equivalent `struct Sample { sequence<octet> data; }`: a uint32
// length and the bytes.
constexpr uint32_t kEncapsulationBytes = 4;
constexpr uint32_t kHeaderBytes = kEncapsulationBytes + 4;
// Payload size Fast DDS preallocates per history slot; larger samples are
// allocated on demand (DYNAMIC_RESERVE), so this only tunes the common case.
constexpr uint32_t kTypicalSampleBytes = 64 * 1024;
// KEEP_ALL is bounded by resource limits in DDS; this many unacknowledged
// samples per endpoint before a reliable writer blocks (at most
// kMaxBlockingMs) and then fails the write.
constexpr int32_t kKeepAllLimit = 5000;
constexpr int32_t kMaxBlockingMs = 100;
// Reliable writers announce their state this often so that lost fragments
// and samples are repaired quickly (Fast DDS' default is 3 s).
constexpr int32_t kHeartbeatMs = 50;
constexpr uint32_t kPeerParticipantRange = 32;
constexpr uint32_t kShmSegmentBytes = 8u * 1024 * 1024;
// take() stops after this many samples so that a writer faster than the host
// cannot keep it inside one call forever.
constexpr uint32_t kMaxTakePerCall = 100000;

frtps::Duration_t duration_ns(int64_t ns) {
  if (ns <= 0) return frtps::c_TimeInfinite;
  return frtps::Duration_t(static_cast<int32_t>(ns / 1000000000),
                           static_cast<uint32_t>(ns % 1000000000));
}

}  // namespace

/// A sample on the host side: either a view of the caller's bytes (write) or
/// an owned buffer reused across take() calls.
struct Sample {
  const uint8_t* view = nullptr;
  size_t view_size = 0;
  std::vector<uint8_t> bytes;
};

/// Registered under the DDS name of the host's schema so that endpoints of
/// different schemas never match; the payload itself is opaque.
class OpaqueType : public fdds::TopicDataType {
 public:
  explicit OpaqueType(const std::string& name) {
    setName(name.c_str());
    m_typeSize = kHeaderBytes + kTypicalSampleBytes;
    m_isGetKeyDefined = false;
    // We have no XTypes description; discovery matches on the type name.
    auto_fill_type_object(false);
    auto_fill_type_information(false);
  }

  bool serialize(void* data, frtps::rtps::SerializedPayload_t* payload) override {
    auto* s = static_cast<Sample*>(data);
    const uint8_t* src = s->view ? s->view : s->bytes.data();
    size_t n = s->view ? s->view_size : s->bytes.size();
    if (n > UINT32_MAX - kHeaderBytes || payload->max_size < kHeaderBytes + n) return false;
    uint8_t* p = payload->data;
    // Encapsulation: CDR_LE (0x0001, big-endian on the wire), options 0.
    p[0] = 0x00;
    p[1] = 0x01;
    p[2] = 0x00;
    p[3] = 0x00;
    uint32_t len = static_cast<uint32_t>(n);
    p[4] = uint8_t(len);
    p[5] = uint8_t(len >> 8);
    p[6] = uint8_t(len >> 16);
    p[7] = uint8_t(len >> 24);
    if (n) std::memcpy(p + kHeaderBytes, src, n);
    payload->length = static_cast<uint32_t>(kHeaderBytes + n);
    payload->encapsulation = CDR_LE;
    return true;
  }

  bool deserialize(frtps::rtps::SerializedPayload_t* payload, void* data) override {
    auto* s = static_cast<Sample*>(data);
    if (payload->length < kHeaderBytes) return false;
    const uint8_t* p = payload->data;
    bool little = p[1] == 0x01;
    if (p[0] != 0x00 || (p[1] != 0x00 && p[1] != 0x01)) return false;  // not plain CDR
    uint32_t len =
        little
            ? (uint32_t(p[4]) | uint32_t(p[5]) << 8 | uint32_t(p[6]) << 16 | uint32_t(p[7]) << 24)
            : (uint32_t(p[7]) | uint32_t(p[6]) << 8 | uint32_t(p[5]) << 16 | uint32_t(p[4]) << 24);
    if (len > payload->length - kHeaderBytes) return false;
    s->view = nullptr;
    s->bytes.resize(len);
    if (len) std::memcpy(s->bytes.data(), p + kHeaderBytes, len);
    return true;
  }

  std::function<uint32_t()> getSerializedSizeProvider(void* data) override {
    auto* s = static_cast<Sample*>(data);
    size_t n = s->view ? s->view_size : s->bytes.size();
    return [n]() { return static_cast<uint32_t>(kHeaderBytes + n); };
  }

  void* createData() override { return new Sample(); }
  void deleteData(void* data) override { delete static_cast<Sample*>(data); }
  bool getKey(void*, frtps::rtps::InstanceHandle_t*, bool) override { return false; }
};

/// State of one endpoint. Counters are written by Fast DDS' listener threads
/// and read by the host thread, hence the mutex.
struct Endpoint : public fdds::DataReaderListener, public fdds::DataWriterListener {
  Endpoint(Transport* t, bool w, pel_qos_t q) : owner(t), writer(w), qos(q) {}

  Transport* owner;
  bool writer;
  pel_qos_t qos;
  std::string host_topic;
  fdds::DataWriter* dw = nullptr;
  fdds::DataReader* dr = nullptr;
  Sample sample;  // reused by take()

  std::mutex mu;
  uint32_t matched = 0;
  int32_t liveliness_alive = 0;  // writers Fast DDS reports alive
  uint32_t alive = 0;            // what we report: alive and matched
  uint64_t lost_events = 0;
  uint64_t deadline_missed = 0;
  uint64_t samples_lost = 0;

  // A writer counts as alive while it is matched and (with a finite lease)
  // Fast DDS holds its liveliness. Every drop of that number is a loss event,
  // whichever of the two notices first: an orderly shutdown unmatches at once,
  // a cut network is noticed by the lease.
  void update_alive_locked() {
    uint32_t now = matched;
    if (qos.liveliness_lease_ns > 0)
      now = std::min<uint32_t>(matched, static_cast<uint32_t>(std::max(0, liveliness_alive)));
    if (now < alive) lost_events += alive - now;
    alive = now;
  }

  // ---- reader callbacks
  void on_data_available(fdds::DataReader*) override { owner->notify_data(); }
  void on_subscription_matched(fdds::DataReader*,
                               const fdds::SubscriptionMatchedStatus& st) override {
    std::lock_guard<std::mutex> lk(mu);
    matched = static_cast<uint32_t>(std::max(0, st.current_count));
    update_alive_locked();
  }
  void on_liveliness_changed(fdds::DataReader*, const fdds::LivelinessChangedStatus& st) override {
    std::lock_guard<std::mutex> lk(mu);
    liveliness_alive = st.alive_count;
    update_alive_locked();
  }
  void on_requested_deadline_missed(fdds::DataReader*,
                                    const fdds::RequestedDeadlineMissedStatus& st) override {
    std::lock_guard<std::mutex> lk(mu);
    deadline_missed = static_cast<uint64_t>(st.total_count);
  }
  void on_sample_lost(fdds::DataReader*, const fdds::SampleLostStatus& st) override {
    std::lock_guard<std::mutex> lk(mu);
    samples_lost = static_cast<uint64_t>(st.total_count);
  }

  // ---- writer callbacks
  void on_publication_matched(fdds::DataWriter*,
                              const fdds::PublicationMatchedStatus& st) override {
    std::lock_guard<std::mutex> lk(mu);
    matched = static_cast<uint32_t>(std::max(0, st.current_count));
    alive = matched;
  }
  void on_offered_deadline_missed(fdds::DataWriter*,
                                  const fdds::OfferedDeadlineMissedStatus& st) override {
    std::lock_guard<std::mutex> lk(mu);
    deadline_missed = static_cast<uint64_t>(st.total_count);
  }
};

// ---------------------------------------------------------------------------
// Parameter parsing

TransportKind parse_transport_kind(const std::string& s) {
  if (s == "udp") return TransportKind::Udp;
  if (s == "shm") return TransportKind::Shm;
  if (s == "default") return TransportKind::Default;
  throw ConfigError("parameter 'transport': '" + s + "' is not one of udp, shm, default");
}

namespace {

std::string trim(const std::string& s) {
  size_t b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return {};
  size_t e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

// Empty string if `s` is a dotted-quad IPv4 unicast address, else why not.
std::string ipv4_unicast_problem(const std::string& s) {
  in_addr a{};
  if (inet_pton(AF_INET, s.c_str(), &a) != 1) return "is not a dotted-quad IPv4 address";
  uint32_t h = ntohl(a.s_addr);
  if (h == 0) return "is the unspecified address";
  if ((h >> 28) == 0xE) return "is a multicast address";
  if (h == 0xFFFFFFFFu) return "is the broadcast address";
  return {};
}

}  // namespace

std::vector<std::string> parse_peers(const std::string& s) {
  std::vector<std::string> out;
  if (trim(s).empty()) return out;
  size_t start = 0;
  int index = 0;
  while (true) {
    size_t comma = s.find(',', start);
    std::string item =
        trim(s.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (item.empty())
      throw ConfigError("parameter 'peers': entry " + std::to_string(index) +
                        " is empty (expected comma-separated IPv4 addresses, e.g. "
                        "\"10.0.0.1,10.0.0.2\")");
    std::string why = ipv4_unicast_problem(item);
    if (!why.empty())
      throw ConfigError("parameter 'peers': entry " + std::to_string(index) + " '" + item + "' " +
                        why + " (expected IPv4 unicast addresses)");
    out.push_back(item);
    if (comma == std::string::npos) break;
    start = comma + 1;
    ++index;
  }
  return out;
}

void check_interface(const std::string& s) {
  if (s.empty()) return;
  std::string why = ipv4_unicast_problem(s);
  if (!why.empty())
    throw ConfigError("parameter 'interface': '" + s + "' " + why +
                      " (expected the IPv4 address of a local interface, or empty for all)");
}

// ---------------------------------------------------------------------------
// Table trampolines

namespace {

Transport* self(const pel_transport_t* t) {
  return static_cast<Transport*>(t->ctx);
}

pel_status_t t_open_writer(const pel_transport_t* t, const char* topic, const char* type,
                           const pel_qos_t* qos, uint32_t* id) {
  return self(t)->open(true, topic, type, qos, id);
}
pel_status_t t_open_reader(const pel_transport_t* t, const char* topic, const char* type,
                           const pel_qos_t* qos, uint32_t* id) {
  return self(t)->open(false, topic, type, qos, id);
}
pel_status_t t_write(const pel_transport_t* t, uint32_t id, const void* data, size_t size) {
  return self(t)->write(id, data, size);
}
pel_status_t t_take(const pel_transport_t* t, uint32_t id, pel_sample_fn fn, void* user,
                    uint32_t* count) {
  return self(t)->take(id, fn, user, count);
}
pel_status_t t_wait(const pel_transport_t* t, int64_t timeout_ns) {
  return self(t)->wait(timeout_ns);
}
pel_status_t t_reader_status(const pel_transport_t* t, uint32_t id, pel_endpoint_status_t* out) {
  return self(t)->status(false, id, out);
}
pel_status_t t_writer_status(const pel_transport_t* t, uint32_t id, pel_endpoint_status_t* out) {
  return self(t)->status(true, id, out);
}
const char* t_last_error(const pel_transport_t* t) {
  return self(t)->last_error();
}

// Every entry point catches: nothing may unwind into the host's C code.
template <class F>
pel_status_t guard(std::string& err, F&& f) {
  try {
    return f();
  } catch (const std::exception& e) {
    err = e.what();
  } catch (...) {
    err = "unknown exception in the DDS transport";
  }
  return PEL_ERR_RUNTIME;
}

}  // namespace

// ---------------------------------------------------------------------------
// Transport

Transport::Transport(Config cfg, LogFn log) : cfg_(std::move(cfg)), log_(std::move(log)) {
  table_.struct_size = sizeof(pel_transport_t);
  table_.ctx = this;
  table_.open_writer = t_open_writer;
  table_.open_reader = t_open_reader;
  table_.write = t_write;
  table_.take = t_take;
  table_.wait = t_wait;
  table_.reader_status = t_reader_status;
  table_.writer_status = t_writer_status;
  table_.last_error = t_last_error;
}

Transport::~Transport() {
  try {
    stop();
  } catch (...) {
  }
}

pel_status_t Transport::fail(pel_status_t st, std::string msg) {
  last_error_ = std::move(msg);
  return st;
}

void Transport::set_config(Config cfg) {
  if (participant_)
    throw Error("DDS transport: cannot reconfigure while active", PEL_ERR_WRONG_STATE);
  cfg_ = std::move(cfg);
}

void Transport::start() {
  if (participant_) throw Error("DDS transport already active", PEL_ERR_WRONG_STATE);

  // Two participants in one process (tests, benchmarks) must talk over the
  // configured transport exactly as two processes would, not through Fast
  // DDS' in-process shortcut. This is process-wide, but this plugin is the
  // only user of Fast DDS in a Pelorus process.
  frtps::LibrarySettingsAttributes lib;
  lib.intraprocess_delivery = frtps::INTRAPROCESS_OFF;
  frtps::xmlparser::XMLProfileManager::library_settings(lib);

  fdds::DomainParticipantQos pq = fdds::PARTICIPANT_QOS_DEFAULT;
  pq.name(cfg_.participant_name);
  auto& disc = pq.wire_protocol().builtin.discovery_config;
  disc.leaseDuration = frtps::Duration_t(static_cast<long double>(cfg_.participant_lease_s));
  disc.leaseDuration_announcementperiod =
      frtps::Duration_t(static_cast<long double>(cfg_.participant_lease_s / 10.0));

  auto udp = [&] {
    auto d = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
    if (!cfg_.interface.empty()) d->interfaceWhiteList.push_back(cfg_.interface);
    // A peer address is probed on the ports of participant ids 0..N-1 of the
    // domain. Fast DDS numbers participants per process without reusing ids,
    // so a process that restarts its transport (or a test that runs many)
    // needs more than the default 4.
    d->maxInitialPeersRange = kPeerParticipantRange;
    return d;
  };
  auto shm = [] {
    auto d = std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>();
    d->segment_size(kShmSegmentBytes);
    return d;
  };
  switch (cfg_.transport) {
    case TransportKind::Udp:
      pq.transport().use_builtin_transports = false;
      pq.transport().user_transports.push_back(udp());
      break;
    case TransportKind::Shm:
      pq.transport().use_builtin_transports = false;
      pq.transport().user_transports.push_back(shm());
      break;
    case TransportKind::Default:
      if (!cfg_.interface.empty() || !cfg_.peers.empty()) {
        // The builtin UDP transport cannot be tuned: rebuild the same pair.
        pq.transport().use_builtin_transports = false;
        pq.transport().user_transports.push_back(shm());
        pq.transport().user_transports.push_back(udp());
      }
      break;
  }
  for (const auto& peer : cfg_.peers) {
    frtps::rtps::Locator_t loc;
    loc.kind = LOCATOR_KIND_UDPv4;
    frtps::rtps::IPLocator::setIPv4(loc, peer);
    loc.port = 0;  // Fast DDS expands port 0 to the well-known ports of the domain
    pq.wire_protocol().builtin.initialPeersList.push_back(loc);
  }

  auto* factory = fdds::DomainParticipantFactory::get_instance();
  participant_ = factory->create_participant(cfg_.domain_id, pq, nullptr, fdds::StatusMask::none());
  if (!participant_) {
    throw Error("Fast DDS could not create a participant on domain " +
                std::to_string(cfg_.domain_id) +
                " (see Fast DDS' messages on stderr; a domain's ports may be in use or the "
                "interface address may not exist)");
  }
  publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (!publisher_ || !subscriber_) {
    stop();
    throw Error("Fast DDS could not create a publisher/subscriber");
  }
  {
    std::lock_guard<std::mutex> lk(assert_mu_);
    stop_asserting_ = false;
  }
  asserter_ = std::thread([this] { assert_loop(); });
  const char* kinds[] = {"udp", "shm", "default"};
  std::string peers;
  for (const auto& p : cfg_.peers) peers += (peers.empty() ? "" : ",") + p;
  log_(PEL_LOG_INFO, "DDS participant '" + cfg_.participant_name + "' on domain " +
                         std::to_string(cfg_.domain_id) + ", transport " +
                         kinds[int(cfg_.transport)] +
                         (cfg_.interface.empty() ? "" : ", interface " + cfg_.interface) +
                         (peers.empty() ? ", multicast discovery" : ", peers " + peers));
}

void Transport::stop() {
  if (asserter_.joinable()) {
    {
      std::lock_guard<std::mutex> lk(assert_mu_);
      stop_asserting_ = true;
      leased_writers_.clear();
    }
    assert_cv_.notify_all();
    asserter_.join();
  }
  if (participant_) {
    // Deleting the entities first guarantees no listener runs once the
    // endpoints (which are the listeners) are freed below.
    participant_->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
  participant_ = nullptr;
  publisher_ = nullptr;
  subscriber_ = nullptr;
  topics_.clear();
  types_.clear();
  endpoints_.clear();
  {
    std::lock_guard<std::mutex> lk(wait_mu_);
    data_signalled_ = true;
  }
  wait_cv_.notify_all();
}

// Reliable writers with a lease use MANUAL_BY_TOPIC liveliness, asserted here
// at a quarter of the lease. AUTOMATIC liveliness would need no thread, but
// Fast DDS 2.9 keeps it per participant on the reader's side: any remote
// participant's automatic assertion revives every automatic writer, including
// those of a process that was killed (seen in dds_Transport.LivelinessLost...:
// a dead writer came back to life when a second writer appeared). Per-writer
// assertions do not have that problem; they ride on reliable heartbeats, so
// best-effort writers keep AUTOMATIC liveliness (README: known limitation).
void Transport::assert_loop() {
  std::unique_lock<std::mutex> lk(assert_mu_);
  while (!stop_asserting_) {
    int64_t period = int64_t(1000000000);
    for (auto& [ep, p] : leased_writers_) {
      ep->dw->assert_liveliness();
      period = std::min(period, p);
    }
    assert_cv_.wait_for(lk, std::chrono::nanoseconds(period), [&] { return stop_asserting_; });
  }
}

void Transport::notify_data() {
  {
    std::lock_guard<std::mutex> lk(wait_mu_);
    data_signalled_ = true;
  }
  wait_cv_.notify_all();
}

pel_status_t Transport::find(bool writer, uint32_t id, const char* fn, Endpoint** out) {
  *out = nullptr;
  if (!participant_)
    return fail(PEL_ERR_WRONG_STATE, std::string(fn) + ": the DDS transport is not active");
  if (id == 0 || id > endpoints_.size() || endpoints_[id - 1]->writer != writer)
    return fail(PEL_ERR_NOT_FOUND, std::string(fn) + ": no " + (writer ? "writer" : "reader") +
                                       " with id " + std::to_string(id));
  *out = endpoints_[id - 1].get();
  return PEL_OK;
}

pel_status_t Transport::open(bool writer, const char* topic, const char* type_name,
                             const pel_qos_t* qos_in, uint32_t* id) {
  return guard(last_error_, [&]() -> pel_status_t {
    const char* fn = writer ? "open_writer" : "open_reader";
    const std::string f = fn;
    if (!participant_) return fail(PEL_ERR_WRONG_STATE, f + ": the DDS transport is not active");
    if (!topic || !type_name || !qos_in || !id)
      return fail(PEL_ERR_INVALID_ARGUMENT, f + ": null argument");
    if (qos_in->struct_size < sizeof(pel_qos_t))
      return fail(PEL_ERR_INVALID_ARGUMENT,
                  f + ": pel_qos_t.struct_size " + std::to_string(qos_in->struct_size) +
                      " is smaller than " + std::to_string(sizeof(pel_qos_t)));
    pel_qos_t q = *qos_in;
    const std::string where = f + "('" + topic + "', '" + type_name + "'): ";
    if (q.reliability != PEL_QOS_BEST_EFFORT && q.reliability != PEL_QOS_RELIABLE)
      return fail(PEL_ERR_INVALID_ARGUMENT,
                  where + "reliability " + std::to_string(q.reliability) + " is not 0 or 1");
    if (q.deadline_ns < 0 || q.liveliness_lease_ns < 0)
      return fail(PEL_ERR_INVALID_ARGUMENT, where + "negative deadline or liveliness lease");
    constexpr int64_t kMaxDurationNs = int64_t(INT32_MAX) * 1000000000;
    if (q.deadline_ns >= kMaxDurationNs || q.liveliness_lease_ns >= kMaxDurationNs)
      return fail(PEL_ERR_INVALID_ARGUMENT, where + "deadline or lease beyond 2^31 s");
    if (q.liveliness_lease_ns > 0 && q.liveliness_lease_ns < 1000000)
      return fail(PEL_ERR_INVALID_ARGUMENT, where + "liveliness lease below 1 ms");
    if (q.history_depth > uint32_t(kKeepAllLimit))
      return fail(PEL_ERR_INVALID_ARGUMENT, where + "history depth " +
                                                std::to_string(q.history_depth) + " above " +
                                                std::to_string(kKeepAllLimit));

    std::string err;
    std::string dds_topic = dds_topic_name(topic, &err);
    if (dds_topic.empty()) return fail(PEL_ERR_INVALID_ARGUMENT, where + err);
    std::string dds_type = dds_type_name(type_name, &err);
    if (dds_type.empty()) return fail(PEL_ERR_INVALID_ARGUMENT, where + err);

    if (!types_.count(dds_type)) {
      fdds::TypeSupport ts(new OpaqueType(dds_type));
      if (ts.register_type(participant_) != ReturnCode_t::RETCODE_OK)
        return fail(PEL_ERR_RUNTIME, where + "Fast DDS refused to register type " + dds_type);
      types_[dds_type] = true;
    }
    fdds::Topic* t = nullptr;
    auto it = topics_.find(dds_topic);
    if (it != topics_.end()) {
      if (it->second.host_type != type_name)
        return fail(PEL_ERR_INVALID_ARGUMENT, where + "this transport already has topic '" + topic +
                                                  "' open with type '" + it->second.host_type +
                                                  "'");
      t = it->second.topic;
    } else {
      t = participant_->create_topic(dds_topic, dds_type, fdds::TOPIC_QOS_DEFAULT);
      if (!t)
        return fail(PEL_ERR_INVALID_ARGUMENT,
                    where + "Fast DDS refused topic '" + dds_topic + "' of type " + dds_type);
      topics_[dds_topic] = {t, type_name};
    }

    auto ep = std::make_unique<Endpoint>(this, writer, q);
    ep->host_topic = topic;
    const bool reliable = q.reliability == PEL_QOS_RELIABLE;
    const bool keep_all = q.history_depth == 0;
    const int32_t limit = keep_all ? kKeepAllLimit : int32_t(q.history_depth);
    // See assert_loop(): per-writer assertions travel in reliable heartbeats,
    // which best-effort writers do not send, so those stay AUTOMATIC.
    const bool manual_liveliness = reliable && q.liveliness_lease_ns > 0;
    auto fill_common = [&](auto& qos) {
      qos.reliability().kind =
          reliable ? fdds::RELIABLE_RELIABILITY_QOS : fdds::BEST_EFFORT_RELIABILITY_QOS;
      qos.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
      qos.history().kind = keep_all ? fdds::KEEP_ALL_HISTORY_QOS : fdds::KEEP_LAST_HISTORY_QOS;
      qos.history().depth = keep_all ? 1 : int32_t(q.history_depth);
      qos.resource_limits().max_instances = 1;
      qos.resource_limits().max_samples_per_instance = limit;
      qos.resource_limits().max_samples = limit;
      qos.resource_limits().allocated_samples = std::min(limit, 16);
      qos.deadline().period = duration_ns(q.deadline_ns);
      qos.liveliness().kind =
          manual_liveliness ? fdds::MANUAL_BY_TOPIC_LIVELINESS_QOS : fdds::AUTOMATIC_LIVELINESS_QOS;
      qos.liveliness().lease_duration = duration_ns(q.liveliness_lease_ns);
      qos.endpoint().history_memory_policy = frtps::rtps::DYNAMIC_RESERVE_MEMORY_MODE;
      qos.data_sharing().off();
    };

    if (writer) {
      fdds::DataWriterQos wq = fdds::DATAWRITER_QOS_DEFAULT;
      fill_common(wq);
      wq.reliability().max_blocking_time = frtps::Duration_t(0, kMaxBlockingMs * 1000000u);
      // Assert liveliness four times per lease so one lost announcement
      // never costs the reader its writer.
      wq.liveliness().announcement_period = q.liveliness_lease_ns > 0
                                                ? duration_ns(q.liveliness_lease_ns / 4)
                                                : frtps::c_TimeInfinite;
      wq.reliable_writer_qos().times.heartbeatPeriod =
          frtps::Duration_t(0, uint32_t(kHeartbeatMs) * 1000000u);
      wq.publish_mode().kind = fdds::SYNCHRONOUS_PUBLISH_MODE;
      ep->dw = publisher_->create_datawriter(t, wq, ep.get(), fdds::StatusMask::all());
      if (!ep->dw) return fail(PEL_ERR_RUNTIME, where + "Fast DDS could not create the DataWriter");
    } else {
      fdds::DataReaderQos rq = fdds::DATAREADER_QOS_DEFAULT;
      fill_common(rq);
      ep->dr = subscriber_->create_datareader(t, rq, ep.get(), fdds::StatusMask::all());
      if (!ep->dr) return fail(PEL_ERR_RUNTIME, where + "Fast DDS could not create the DataReader");
    }
    if (writer && manual_liveliness) {
      std::lock_guard<std::mutex> lk(assert_mu_);
      leased_writers_.push_back({ep.get(), q.liveliness_lease_ns / 4});
    }
    assert_cv_.notify_all();
    endpoints_.push_back(std::move(ep));
    *id = static_cast<uint32_t>(endpoints_.size());
    log_(PEL_LOG_DEBUG, std::string(writer ? "writer " : "reader ") + std::to_string(*id) +
                            " on DDS topic " + dds_topic + " type " + dds_type);
    return PEL_OK;
  });
}

pel_status_t Transport::write(uint32_t id, const void* data, size_t size) {
  return guard(last_error_, [&]() -> pel_status_t {
    Endpoint* ep = nullptr;
    if (pel_status_t st = find(true, id, "write", &ep)) return st;
    if (!data && size)
      return fail(PEL_ERR_INVALID_ARGUMENT, "write: null data with size " + std::to_string(size));
    if (size > UINT32_MAX - kHeaderBytes)
      return fail(PEL_ERR_INVALID_ARGUMENT, "write: sample of " + std::to_string(size) +
                                                " bytes is larger than DDS can carry");
    Sample s;
    s.view = static_cast<const uint8_t*>(data);
    s.view_size = size;
    static const uint8_t kEmpty = 0;
    if (!s.view) s.view = &kEmpty;  // a non-null view even for empty samples
    if (!ep->dw->write(&s))
      return fail(PEL_ERR_RUNTIME, "write on '" + ep->host_topic +
                                       "' failed: the writer's history is full (a "
                                       "matched reliable reader has not acknowledged " +
                                       std::to_string(kKeepAllLimit) + " samples within " +
                                       std::to_string(kMaxBlockingMs) +
                                       " ms) or Fast DDS rejected the sample");
    return PEL_OK;
  });
}

pel_status_t Transport::take(uint32_t id, pel_sample_fn fn, void* user, uint32_t* count) {
  return guard(last_error_, [&]() -> pel_status_t {
    if (count) *count = 0;
    Endpoint* ep = nullptr;
    if (pel_status_t st = find(false, id, "take", &ep)) return st;
    if (!fn) return fail(PEL_ERR_INVALID_ARGUMENT, "take: null callback");
    uint32_t n = 0;
    fdds::SampleInfo info;
    while (n < kMaxTakePerCall &&
           ep->dr->take_next_sample(&ep->sample, &info) == ReturnCode_t::RETCODE_OK) {
      // Samples without data are Fast DDS' notices of writers going away.
      if (!info.valid_data) continue;
      fn(user, ep->sample.bytes.data(), ep->sample.bytes.size());
      ++n;
    }
    if (count) *count = n;
    return PEL_OK;
  });
}

pel_status_t Transport::wait(int64_t timeout_ns) {
  return guard(last_error_, [&]() -> pel_status_t {
    if (!participant_) return fail(PEL_ERR_WRONG_STATE, "wait: the DDS transport is not active");
    auto any_unread = [&] {
      for (auto& ep : endpoints_)
        if (ep->dr && ep->dr->get_unread_count() > 0) return true;
      return false;
    };
    std::unique_lock<std::mutex> lk(wait_mu_);
    if (data_signalled_) {
      // The flag may be left over from samples already taken: only return
      // at once if something is really there.
      data_signalled_ = false;
      lk.unlock();
      if (any_unread()) return PEL_OK;
      lk.lock();
    }
    if (timeout_ns > 0) {
      // Spurious wake-ups are allowed, so a cap keeps the arithmetic finite.
      constexpr int64_t kCapNs = int64_t(3600) * 1000000000;
      wait_cv_.wait_for(lk, std::chrono::nanoseconds(std::min(timeout_ns, kCapNs)),
                        [&] { return data_signalled_; });
    }
    data_signalled_ = false;
    return PEL_OK;
  });
}

pel_status_t Transport::status(bool writer, uint32_t id, pel_endpoint_status_t* out) {
  return guard(last_error_, [&]() -> pel_status_t {
    const char* fn = writer ? "writer_status" : "reader_status";
    Endpoint* ep = nullptr;
    if (pel_status_t st = find(writer, id, fn, &ep)) return st;
    if (!out) return fail(PEL_ERR_INVALID_ARGUMENT, std::string(fn) + ": null output");
    pel_endpoint_status_t s{};
    s.struct_size = sizeof s;
    {
      std::lock_guard<std::mutex> lk(ep->mu);
      s.matched = ep->matched;
      s.alive = ep->alive;
      s.lost_events = ep->lost_events;
      s.deadline_missed = ep->deadline_missed;
      s.samples_lost = ep->samples_lost;
    }
    // A caller built against an older, shorter struct gets only its prefix.
    size_t n = out->struct_size ? std::min<size_t>(out->struct_size, sizeof s) : sizeof s;
    s.struct_size = static_cast<uint32_t>(n);
    std::memcpy(out, &s, n);
    return PEL_OK;
  });
}

}  // namespace pelorus::dds
