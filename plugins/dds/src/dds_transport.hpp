// The DDS transport behind the org.pelorus.dds plugin: one Fast DDS
// DomainParticipant that carries the host's cross-process connections as
// topics of opaque byte samples (see framework/include/pelorus/abi/transport.h).
//
// Kept apart from the Node wrapper so that the lifecycle (participant created
// on start(), everything torn down on stop()) and the C function table are in
// one place; the plugin only parses parameters and forwards the lifecycle.
#pragma once

#include <pelorus/abi/transport.h>

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace eprosima::fastdds::dds {
class DomainParticipant;
class Publisher;
class Subscriber;
class Topic;
}  // namespace eprosima::fastdds::dds

namespace pelorus::dds {

enum class TransportKind { Udp, Shm, Default };

struct Config {
  int domain_id = 0;
  TransportKind transport = TransportKind::Default;
  std::vector<std::string> peers;  // IPv4 unicast initial peers
  std::string interface;           // IPv4 whitelist, "" = all interfaces
  std::string participant_name;
  double participant_lease_s = 10.0;  // a silent remote participant is dropped after this
};

/// Parses "udp" | "shm" | "default"; throws pelorus::ConfigError otherwise.
TransportKind parse_transport_kind(const std::string& s);
/// Parses "10.0.0.1, 10.0.0.2" (empty = none); throws pelorus::ConfigError
/// naming the bad entry.
std::vector<std::string> parse_peers(const std::string& s);
/// Checks an IPv4 interface address ("" allowed); throws pelorus::ConfigError.
void check_interface(const std::string& s);

struct Endpoint;
class OpaqueType;

class Transport {
 public:
  using LogFn = std::function<void(pel_log_level_t, const std::string&)>;

  Transport(Config cfg, LogFn log);
  ~Transport();
  Transport(const Transport&) = delete;
  Transport& operator=(const Transport&) = delete;

  /// Replaces the configuration; only while stopped.
  void set_config(Config cfg);
  /// Creates the participant; throws pelorus::Error on failure.
  void start();
  /// Deletes every endpoint and the participant. Idempotent.
  void stop();
  bool started() const { return participant_ != nullptr; }

  /// The ABI table; valid for the lifetime of this object (calls before
  /// start() or after stop() fail with PEL_ERR_WRONG_STATE).
  const pel_transport_t* table() const { return &table_; }

  // Implementations behind the table (public for the trampolines).
  pel_status_t open(bool writer, const char* topic, const char* type_name, const pel_qos_t* qos,
                    uint32_t* id);
  pel_status_t write(uint32_t id, const void* data, size_t size);
  pel_status_t take(uint32_t id, pel_sample_fn fn, void* user, uint32_t* count);
  pel_status_t wait(int64_t timeout_ns);
  pel_status_t status(bool writer, uint32_t id, pel_endpoint_status_t* out);
  const char* last_error() const { return last_error_.c_str(); }

  /// Called from Fast DDS threads when a reader got data.
  void notify_data();

 private:
  pel_status_t fail(pel_status_t st, std::string msg);
  pel_status_t find(bool writer, uint32_t id, const char* fn, Endpoint** out);

  Config cfg_;
  LogFn log_;
  pel_transport_t table_{};
  std::string last_error_;

  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  struct TopicEntry {
    eprosima::fastdds::dds::Topic* topic;
    std::string host_type;
  };
  std::map<std::string, TopicEntry> topics_;  // by DDS topic name
  std::map<std::string, bool> types_;         // DDS type names registered on the participant
  // Index = endpoint id - 1 (ids start at 1 so that 0 is never valid).
  std::vector<std::unique_ptr<Endpoint>> endpoints_;

  // Asserts the liveliness of writers with a lease (see start()).
  void assert_loop();
  std::thread asserter_;
  std::mutex assert_mu_;  // guards the writer list below and stop_asserting_
  std::condition_variable assert_cv_;
  bool stop_asserting_ = false;
  std::vector<std::pair<Endpoint*, int64_t>> leased_writers_;  // writer, assertion period ns

  std::mutex wait_mu_;
  std::condition_variable wait_cv_;
  bool data_signalled_ = false;
};

}  // namespace pelorus::dds
