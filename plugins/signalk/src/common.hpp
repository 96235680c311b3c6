// Parameters and helpers both Signal K nodes share: server URL, access token (a parameter or
// an environment variable, so that secrets stay out of graph files), reconnect policy, and
// forwarding the client's log lines to the host log from the graph thread.
#pragma once

#include <cstdlib>
#include <pelorus/sdk/plugin.hpp>
#include <string>

#include "stream_client.hpp"

namespace pelorus::signalk {

inline PluginSpec& connection_params(PluginSpec& s, const std::string& default_url) {
  return s
      .param_string("url", default_url,
                    "the server's WebSocket stream, ws://HOST:PORT/signalk/v1/stream[?query]")
      .param_string("token", "",
                    "access token, sent as 'Authorization: Bearer <token>' (empty: token_env, "
                    "then none)")
      .param_string("token_env", "SIGNALK_TOKEN",
                    "environment variable read for the token when 'token' is empty")
      .param_int("queue_max", 1000, 1, 1000000,
                 "bounded queue (messages); when full the oldest is dropped and counted")
      .param_double("reconnect_min_s", 0.5, 0.01, 3600, "s", "first retry delay (doubles)")
      .param_double("reconnect_max_s", 30.0, 0.01, 3600, "s", "longest retry delay")
      .param_double("connect_timeout_s", 5.0, 0.1, 600, "s", "TCP connect + upgrade timeout");
}

inline ClientOptions connection_options(const Node& n, const std::string& node, bool receive) {
  ClientOptions o;
  o.url = n.param_string("url");
  o.token = n.param_string("token");
  if (o.token.empty()) {
    const std::string env = n.param_string("token_env");
    if (const char* v = env.empty() ? nullptr : std::getenv(env.c_str())) o.token = v;
  }
  o.queue_max = static_cast<size_t>(n.param_int("queue_max"));
  o.backoff_min_s = n.param_double("reconnect_min_s");
  o.backoff_max_s = n.param_double("reconnect_max_s");
  o.connect_timeout_s = n.param_double("connect_timeout_s");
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
