// A Signal K WebSocket stream client (/signalk/v1/stream) that never blocks its caller.
//
// The graph thread only touches a bounded queue (send) and two drained lists (received
// messages, log lines); connecting, writing and reading run on a private Boost.Asio thread.
// A full queue drops its oldest message and counts it. A lost or refused connection is
// retried with exponential backoff; every failure is counted and logged with the URL (the
// access token never appears in a log line).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace pelorus::signalk {

struct WsUrl {
  std::string host, port, target;  // target: path + query
};
// Parses "ws://host[:port]/path[?query]" (port 80 by default). Throws std::invalid_argument
// naming what is wrong (wss:// is refused: TLS is not built in).
WsUrl parse_ws_url(const std::string& url);

struct ClientOptions {
  std::string url;
  std::string token;  // sent as "Authorization: Bearer <token>" with the upgrade request
  size_t queue_max = 1000;
  double backoff_min_s = 0.5, backoff_max_s = 30.0;
  double connect_timeout_s = 5.0;
  bool receive = false;  // keep incoming text messages for take_received()
};

struct ClientStats {
  bool connected = false;
  uint64_t connects = 0;  // successful handshakes
  uint64_t failures = 0;  // failed connection attempts and lost connections
  uint64_t queued = 0, sent = 0, dropped = 0, received = 0;
  uint64_t received_bytes = 0, sent_bytes = 0;
};

struct LogLine {
  int level;  // 0 info, 1 warn, 2 error
  std::string text;
};

class StreamClient {
 public:
  explicit StreamClient(ClientOptions o);  // throws std::invalid_argument on a bad URL
  ~StreamClient();
  StreamClient(const StreamClient&) = delete;
  StreamClient& operator=(const StreamClient&) = delete;

  void start();
  // Waits up to flush_s for the queue to drain (if connected), closes, joins the thread.
  void stop(double flush_s);
  void send(std::string text);
  std::vector<std::string> take_received();
  std::vector<LogLine> take_log();
  ClientStats stats() const;
  const std::string& url() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pelorus::signalk
