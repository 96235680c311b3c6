#include "foxglove_ws.hpp"

// clang-format off
#include <utility>  // before Asio: Boost 1.74 uses std::exchange without including it
// clang-format on

#include <algorithm>
#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>
#include <cstdlib>
#include <deque>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>
#include <vector>

namespace pelorus::host {
namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;
using json = nlohmann::json;

constexpr uint8_t kOpMessageData = 0x01;
constexpr uint8_t kOpTime = 0x02;
constexpr uint64_t kTimeEveryNs = 100000000;  // a time message at most every 100 ms of run time

struct Channel {
  uint32_t id;
  std::string topic, schema_name, schema;
};

struct Frame {
  bool text = false;
  std::shared_ptr<const std::string> data;
};

void put_le(std::string& s, uint64_t v, int n) {
  for (int i = 0; i < n; ++i) s.push_back(char(uint8_t(v >> (8 * i))));
}

struct Client {
  explicit Client(tcp::socket s) : ws(std::move(s)) {}
  websocket::stream<tcp::socket> ws;
  beast::flat_buffer in;
  // Guarded by the server's mutex.
  std::deque<Frame> queue;
  bool writing = false, open = false;
  std::map<uint32_t, uint32_t> subscriptions;  // subscription id -> channel id
  uint64_t sent = 0, dropped = 0;
};

}  // namespace

struct FoxgloveServer::Impl {
  asio::io_context io;
  tcp::acceptor acceptor{io};
  std::thread thread;
  mutable std::mutex mutex;
  std::vector<Channel> channels;
  std::vector<std::shared_ptr<Client>> clients;
  uint64_t served = 0, closed_sent = 0, closed_dropped = 0;
  uint64_t last_time = 0;
  bool time_sent = false;

  static Frame text(const json& j) { return {true, std::make_shared<const std::string>(j.dump())}; }
  json advertise(const std::vector<Channel>& list) const {
    json a = json::array();
    for (const auto& c : list)
      a.push_back({{"id", c.id},
                   {"topic", c.topic},
                   {"encoding", "json"},
                   {"schemaName", c.schema_name},
                   {"schema", c.schema},
                   {"schemaEncoding", "jsonschema"}});
    return {{"op", "advertise"}, {"channels", a}};
  }
  // Mutex held. Drop-oldest: a slow client loses old pictures, the run loses nothing.
  static void enqueue(Client& c, Frame f) {
    if (c.queue.size() >= kQueueLimit) {
      c.queue.pop_front();
      c.dropped++;
    }
    c.queue.push_back(std::move(f));
  }

  void accept() {
    acceptor.async_accept([this](beast::error_code ec, tcp::socket s) {
      if (ec) return;  // closed: the server stops
      auto c = std::make_shared<Client>(std::move(s));
      c->ws.set_option(websocket::stream_base::decorator([](websocket::response_type& res) {
        res.set(beast::http::field::sec_websocket_protocol, "foxglove.websocket.v1");
        res.set(beast::http::field::server, "pelorus");
      }));
      c->ws.async_accept([this, c](beast::error_code e) {
        if (e) return;
        {
          std::lock_guard<std::mutex> lock(mutex);
          c->open = true;
          served++;
          clients.push_back(c);
          enqueue(*c, text({{"op", "serverInfo"},
                            {"name", "pelorus"},
                            {"capabilities", json::array({"time"})},
                            {"supportedEncodings", json::array()},
                            {"metadata", json::object()},
                            {"sessionId", std::to_string(served)}}));
          enqueue(*c, text(advertise(channels)));
        }
        write_next(c);
        read(c);
      });
      accept();
    });
  }

  void read(const std::shared_ptr<Client>& c) {
    c->ws.async_read(c->in, [this, c](beast::error_code ec, size_t) {
      if (ec) {
        close(c);
        return;
      }
      if (c->ws.got_text()) handle(*c, beast::buffers_to_string(c->in.data()));
      c->in.consume(c->in.size());
      read(c);
    });
  }

  void handle(Client& c, const std::string& text) {
    json j = json::parse(text, nullptr, false);
    if (!j.is_object() || !j.contains("op") || !j["op"].is_string()) return;
    std::lock_guard<std::mutex> lock(mutex);
    if (j["op"] == "subscribe" && j.contains("subscriptions") && j["subscriptions"].is_array()) {
      for (const auto& s : j["subscriptions"]) {
        if (!s.is_object() || !s.contains("id") || !s.contains("channelId") ||
            !s["id"].is_number_unsigned() || !s["channelId"].is_number_unsigned())
          continue;
        const uint32_t ch = s["channelId"].get<uint32_t>();
        if (ch < channels.size()) c.subscriptions[s["id"].get<uint32_t>()] = ch;
      }
    } else if (j["op"] == "unsubscribe" && j.contains("subscriptionIds") &&
               j["subscriptionIds"].is_array()) {
      for (const auto& id : j["subscriptionIds"])
        if (id.is_number_unsigned()) c.subscriptions.erase(id.get<uint32_t>());
    }
  }

  void write_next(const std::shared_ptr<Client>& c) {
    Frame f;
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (c->writing || !c->open || c->queue.empty()) return;
      c->writing = true;
      f = std::move(c->queue.front());
      c->queue.pop_front();
    }
    c->ws.text(f.text);
    c->ws.async_write(asio::buffer(*f.data), [this, c, f](beast::error_code ec, size_t) {
      {
        std::lock_guard<std::mutex> lock(mutex);
        c->writing = false;
        if (!ec) c->sent++;
      }
      if (ec) {
        close(c);
        return;
      }
      write_next(c);
    });
  }

  void close(const std::shared_ptr<Client>& c) {
    std::lock_guard<std::mutex> lock(mutex);
    if (!c->open) return;
    c->open = false;
    closed_sent += c->sent;
    closed_dropped += c->dropped;
    clients.erase(std::remove(clients.begin(), clients.end(), c), clients.end());
  }
};

FoxgloveServer::FoxgloveServer() : impl_(std::make_unique<Impl>()) {}

FoxgloveServer::~FoxgloveServer() {
  if (!impl_->thread.joinable()) return;
  asio::post(impl_->io, [this] {
    beast::error_code ec;
    impl_->acceptor.close(ec);
    std::lock_guard<std::mutex> lock(impl_->mutex);
    for (auto& c : impl_->clients) beast::get_lowest_layer(c->ws).close(ec);
  });
  impl_->thread.join();
}

bool FoxgloveServer::start(const std::string& where, std::string* error) {
  std::string host = "127.0.0.1", port_text = where;
  if (auto colon = where.rfind(':'); colon != std::string::npos) {
    host = where.substr(0, colon);
    port_text = where.substr(colon + 1);
  }
  if (host == "localhost") host = "127.0.0.1";
  char* end = nullptr;
  const long port = std::strtol(port_text.c_str(), &end, 10);
  if (port_text.empty() || *end != '\0' || port < 0 || port > 65535) {
    *error = "'" + where + "' is not [HOST:]PORT (PORT in 0..65535)";
    return false;
  }
  beast::error_code ec;
  const auto addr = asio::ip::make_address(host, ec);
  if (ec) {
    *error = "'" + host + "' is not an IP address: " + ec.message();
    return false;
  }
  const tcp::endpoint ep(addr, uint16_t(port));
  auto& a = impl_->acceptor;
  if (a.open(ep.protocol(), ec), !ec) a.set_option(asio::socket_base::reuse_address(true), ec);
  if (!ec) a.bind(ep, ec);
  if (!ec) a.listen(asio::socket_base::max_listen_connections, ec);
  if (ec) {
    *error = "cannot listen on " + host + ":" + std::to_string(port) + ": " + ec.message();
    return false;
  }
  impl_->accept();
  impl_->thread = std::thread([this] { impl_->io.run(); });
  return true;
}

uint16_t FoxgloveServer::port() const {
  beast::error_code ec;
  auto ep = impl_->acceptor.local_endpoint(ec);
  return ec ? 0 : ep.port();
}

uint32_t FoxgloveServer::add_channel(const std::string& topic, const std::string& schema_name,
                                     const std::string& schema) {
  std::vector<std::shared_ptr<Client>> wake;
  uint32_t id;
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    id = uint32_t(impl_->channels.size());
    impl_->channels.push_back({id, topic, schema_name, schema});
    for (auto& c : impl_->clients) {
      Impl::enqueue(*c, Impl::text(impl_->advertise({impl_->channels.back()})));
      wake.push_back(c);
    }
  }
  for (auto& c : wake) asio::post(impl_->io, [this, c] { impl_->write_next(c); });
  return id;
}

void FoxgloveServer::publish(uint32_t channel, uint64_t time_ns, const std::string& payload) {
  std::vector<std::shared_ptr<Client>> wake;
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    if (impl_->clients.empty()) return;
    std::shared_ptr<const std::string> time;
    if (!impl_->time_sent || time_ns >= impl_->last_time + kTimeEveryNs) {
      std::string t(1, char(kOpTime));
      put_le(t, time_ns, 8);
      time = std::make_shared<const std::string>(std::move(t));
      impl_->last_time = time_ns;
      impl_->time_sent = true;
    }
    for (auto& c : impl_->clients) {
      bool any = false;
      if (time) Impl::enqueue(*c, {false, time}), any = true;
      for (const auto& [sub, ch] : c->subscriptions) {
        if (ch != channel) continue;
        std::string f(1, char(kOpMessageData));
        put_le(f, sub, 4);
        put_le(f, time_ns, 8);
        f += payload;
        Impl::enqueue(*c, {false, std::make_shared<const std::string>(std::move(f))});
        any = true;
      }
      if (any) wake.push_back(c);
    }
  }
  for (auto& c : wake) asio::post(impl_->io, [this, c] { impl_->write_next(c); });
}

std::string FoxgloveServer::summary() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  uint64_t sent = impl_->closed_sent, dropped = impl_->closed_dropped;
  for (const auto& c : impl_->clients) sent += c->sent, dropped += c->dropped;
  return std::to_string(impl_->served) + " clients, " + std::to_string(sent) + " messages sent, " +
         std::to_string(dropped) + " dropped (slow clients)";
}

}  // namespace pelorus::host
