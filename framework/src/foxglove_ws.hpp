// A Foxglove WebSocket server (protocol foxglove.websocket.v1: serverInfo,
// advertise, subscribe/unsubscribe, binary message data and time) for live runs:
// `pelorus run ... --foxglove-ws [HOST:]PORT` serves the Foxglove view channels
// (foxglove.hpp) to Foxglove or any client of the protocol.
//
// The graph never waits for a client: publish() only appends to each
// subscribed client's bounded queue (the oldest message is dropped and counted
// when a client falls behind) and the network runs on a thread of its own
// (Boost.Beast). A client that stops reading costs memory up to its queue bound,
// never time.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

namespace pelorus::host {

class FoxgloveServer {
 public:
  FoxgloveServer();
  ~FoxgloveServer();  // stops the server and closes every connection
  FoxgloveServer(const FoxgloveServer&) = delete;
  FoxgloveServer& operator=(const FoxgloveServer&) = delete;

  /// "[HOST:]PORT" (HOST defaults to 127.0.0.1; PORT 0 picks a free one); false
  /// (with the reason) if it is malformed or cannot be bound.
  bool start(const std::string& where, std::string* error);
  /// The port actually bound (after start).
  uint16_t port() const;
  /// A channel advertised to every client (those connecting later too).
  uint32_t add_channel(const std::string& topic, const std::string& schema_name,
                       const std::string& schema);
  /// Queues `payload` (JSON) for every client subscribed to `channel`; never blocks.
  void publish(uint32_t channel, uint64_t time_ns, const std::string& payload);
  /// Clients served, messages sent and dropped so far (for the run's log).
  std::string summary() const;

  /// Messages a client may have queued before the oldest are dropped.
  static constexpr size_t kQueueLimit = 1024;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pelorus::host
