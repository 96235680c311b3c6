// Parameters and helpers both Signal K nodes share: server URL, access token (a parameter or
// an environment variable, so that secrets stay out of graph files), reconnect policy, and
// forwarding the client's log lines to the host log from the graph thread.
#pragma once

#include <cstdlib>
#include <pelorus/sdk/plugin.hpp>
#include <string>
#include <type_traits>

#include "stream_client.hpp"

namespace pelorus::signalk {

// The connection parameters of both nodes. A node's config struct derives from it and sets
// its own default url in its constructor.
struct Connection {
  std::string url;
  std::string token;
  std::string token_env = "SIGNALK_TOKEN";
  int64_t queue_max = 1000;
  double reconnect_min_s = 0.5;
  double reconnect_max_s = 30.0;
  double connect_timeout_s = 5.0;
};

// Binds the Connection members of the node's config struct C (defaults from C{}).
template <class C>
PluginSpec& connection_params(PluginSpec& s) {
  static_assert(std::is_base_of_v<Connection, C>, "C derives from Connection");
  using Text = std::string C::*;
  using Int = int64_t C::*;
  using Real = double C::*;
  return s
      .param("url", Text(&C::url),
             "the server's WebSocket stream, ws://HOST:PORT/signalk/v1/stream[?query]")
      .param("token", Text(&C::token),
             "access token, sent as 'Authorization: Bearer <token>' (empty: token_env, then none)")
      .param("token_env", Text(&C::token_env),
             "environment variable read for the token when 'token' is empty")
      .param("queue_max", Int(&C::queue_max), 1, 1000000, "",
             "bounded queue (messages); when full the oldest is dropped and counted")
      .param("reconnect_min_s", Real(&C::reconnect_min_s), 0.01, 3600, "s",
             "first retry delay (doubles)")
      .param("reconnect_max_s", Real(&C::reconnect_max_s), 0.01, 3600, "s", "longest retry delay")
      .param("connect_timeout_s", Real(&C::connect_timeout_s), 0.1, 600, "s",
             "TCP connect + upgrade timeout");
}

inline ClientOptions connection_options(const Connection& c, const std::string& node,
                                        bool receive) {
  ClientOptions o;
  o.url = c.url;
  o.token = c.token;
  if (o.token.empty()) {
    if (const char* v = c.token_env.empty() ? nullptr : std::getenv(c.token_env.c_str()))
      o.token = v;
  }
  o.queue_max = static_cast<size_t>(c.queue_max);
  o.backoff_min_s = c.reconnect_min_s;
  o.backoff_max_s = c.reconnect_max_s;
  o.connect_timeout_s = c.connect_timeout_s;
  if (o.backoff_max_s < o.backoff_min_s)
    throw ConfigError(node + ": reconnect_max_s must be >= reconnect_min_s");
  o.receive = receive;
  try {
    parse_ws_url(o.url);
  } catch (const std::exception& e) {
    throw ConfigError(node + ": " + e.what());
  }
  return o;
}

inline void forward_log(const Node& n, StreamClient& c) {
  for (auto& l : c.take_log()) {
    if (l.level == 0)
      n.log_info(l.text);
    else if (l.level == 1)
      n.log_warn(l.text);
    else
      n.log_error(l.text);
  }
}

inline std::string stats_line(const ClientStats& s) {
  return std::to_string(s.connects) + " connections, " + std::to_string(s.failures) +
         " failures, " + std::to_string(s.queued) + " queued, " + std::to_string(s.sent) +
         " sent (" + std::to_string(s.sent_bytes) + " B), " + std::to_string(s.dropped) +
         " dropped, " + std::to_string(s.received) + " received (" +
         std::to_string(s.received_bytes) + " B)";
}

}  // namespace pelorus::signalk
