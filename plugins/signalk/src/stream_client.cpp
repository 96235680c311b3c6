#include "stream_client.hpp"

// clang-format off
#include <utility>  // before Asio: Boost 1.74 uses std::exchange without including it
// clang-format on

#include <algorithm>
#include <atomic>
#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>

namespace pelorus::signalk {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;

WsUrl parse_ws_url(const std::string& url) {
  const std::string scheme = "ws://";
  if (url.rfind("wss://", 0) == 0)
    throw std::invalid_argument("url '" + url + "': wss:// (TLS) is not supported, use ws://");
  if (url.rfind(scheme, 0) != 0)
    throw std::invalid_argument("url '" + url + "' does not start with ws://");
  std::string rest = url.substr(scheme.size());
  size_t slash = rest.find_first_of("/?");
  std::string authority = rest.substr(0, slash);
  WsUrl u;
  u.target = slash == std::string::npos ? "/" : rest.substr(slash);
  if (u.target[0] == '?') u.target = "/" + u.target;
  if (authority.find('@') != std::string::npos)
    throw std::invalid_argument("url '" + url +
                                "': credentials in the URL are not supported; "
                                "use the token parameter");
  if (!authority.empty() && authority[0] == '[') {  // [v6]:port
    size_t close = authority.find(']');
    if (close == std::string::npos) throw std::invalid_argument("url '" + url + "': bad IPv6 host");
    u.host = authority.substr(1, close - 1);
    std::string after = authority.substr(close + 1);
    if (!after.empty() && after[0] != ':')
      throw std::invalid_argument("url '" + url + "': bad text after the IPv6 host");
    u.port = after.empty() ? "80" : after.substr(1);
  } else {
    size_t colon = authority.rfind(':');
    u.host = authority.substr(0, colon);
    u.port = colon == std::string::npos ? "80" : authority.substr(colon + 1);
  }
  if (u.host.empty()) throw std::invalid_argument("url '" + url + "' has no host");
  if (u.port.empty() || u.port.size() > 5 ||
      !std::all_of(u.port.begin(), u.port.end(), [](char c) { return c >= '0' && c <= '9'; }) ||
      std::stoi(u.port) < 1 || std::stoi(u.port) > 65535)
    throw std::invalid_argument("url '" + url + "': port '" + u.port + "' is not 1..65535");
  return u;
}

struct StreamClient::Impl {
  ClientOptions o;
  WsUrl u;
  asio::io_context io;
  std::optional<asio::executor_work_guard<asio::io_context::executor_type>> work;
  tcp::resolver resolver{io};
  asio::steady_timer retry{io};
  std::unique_ptr<websocket::stream<beast::tcp_stream>> ws;
  http::response<http::string_body> upgrade_response;
  beast::flat_buffer in;
  std::thread thread;
  uint64_t generation = 0;  // bumps per connection attempt: stale handlers see a mismatch
  double backoff_s = 0;
  bool writing = false, stopping = false;
  std::atomic<bool> kicked{false};
  std::string current_write;
  std::string last_error;
  uint64_t same_error = 0;

  mutable std::mutex m;  // guards everything below
  std::condition_variable cv;
  std::deque<std::string> queue;
  std::vector<std::string> received;
  std::vector<LogLine> log;
  ClientStats st;

  void note(int level, std::string text) {
    std::lock_guard<std::mutex> l(m);
    if (log.size() < 1000) log.push_back({level, std::move(text)});
  }

  void connect() {
    if (stopping) return;
    const uint64_t gen = ++generation;
    ws = std::make_unique<websocket::stream<beast::tcp_stream>>(io);
    resolver.async_resolve(u.host, u.port,
                           [this, gen](beast::error_code ec, tcp::resolver::results_type r) {
                             if (gen != generation) return;
                             if (ec) return fail("cannot resolve host '" + u.host + "'", ec);
                             on_resolved(gen, r);
                           });
  }

  void on_resolved(uint64_t gen, const tcp::resolver::results_type& r) {
    auto& low = beast::get_lowest_layer(*ws);
    low.expires_after(std::chrono::milliseconds(int64_t(o.connect_timeout_s * 1000)));
    low.async_connect(r, [this, gen](beast::error_code ec, const tcp::endpoint&) {
      if (gen != generation) return;
      if (ec) return fail("cannot connect", ec);
      ws->set_option(websocket::stream_base::decorator([this](websocket::request_type& req) {
        req.set(http::field::user_agent, "pelorus-signalk");
        if (!o.token.empty()) req.set(http::field::authorization, "Bearer " + o.token);
      }));
      upgrade_response = {};
      ws->async_handshake(
          upgrade_response, u.host + ":" + u.port, u.target, [this, gen](beast::error_code hec) {
            if (gen != generation) return;
            if (hec) {
              const unsigned code = upgrade_response.result_int();
              std::string why = "WebSocket upgrade refused";
              if (code == 401 || code == 403)
                why += " with HTTP " + std::to_string(code) + " (missing or bad access token)";
              else if (code != 0)
                why += " with HTTP " + std::to_string(code);
              return fail(why, hec);
            }
            on_open(gen);
          });
    });
  }

  void on_open(uint64_t gen) {
    beast::get_lowest_layer(*ws).expires_never();
    ws->set_option(websocket::stream_base::timeout::suggested(beast::role_type::client));
    ws->text(true);
    backoff_s = 0;
    same_error = 0;
    last_error.clear();
    {
      std::lock_guard<std::mutex> l(m);
      st.connected = true;
      st.connects++;
    }
    note(0, "connected to " + o.url);
    read(gen);
    pump(gen);
  }

  void read(uint64_t gen) {
    ws->async_read(in, [this, gen](beast::error_code ec, size_t n) {
      if (gen != generation) return;
      if (ec) return fail("connection lost", ec);
      {
        std::lock_guard<std::mutex> l(m);
        st.received++;
        st.received_bytes += n;
        if (o.receive) {
          // Bounded like the send queue: a graph that stops stepping must not grow memory.
          if (received.size() >= o.queue_max) received.erase(received.begin());
          received.push_back(beast::buffers_to_string(in.data()));
        }
      }
      in.consume(in.size());
      read(gen);
    });
  }

  void pump(uint64_t gen) {
    if (writing || !ws || stopping) return;
    {
      std::lock_guard<std::mutex> l(m);
      if (!st.connected || queue.empty()) return;
      current_write = std::move(queue.front());
      queue.pop_front();
    }
    writing = true;
    ws->async_write(asio::buffer(current_write), [this, gen](beast::error_code ec, size_t n) {
      if (gen != generation) return;
      writing = false;
      if (ec) return fail("write failed", ec);
      {
        std::lock_guard<std::mutex> l(m);
        st.sent++;
        st.sent_bytes += n;
      }
      cv.notify_all();
      pump(gen);
    });
  }

  void fail(const std::string& what, beast::error_code ec) {
    ++generation;  // every handler of this connection is now stale
    const bool lost_in_flight = writing;
    writing = false;
    if (ws) {
      beast::error_code ignored;
      beast::get_lowest_layer(*ws).socket().close(ignored);
    }
    {
      std::lock_guard<std::mutex> l(m);
      st.connected = false;
      st.failures++;
      if (lost_in_flight) st.dropped++;
    }
    cv.notify_all();
    if (stopping) return;
    backoff_s = backoff_s == 0 ? o.backoff_min_s : std::min(o.backoff_max_s, backoff_s * 2);
    std::string msg = o.url + ": " + what + ": " + ec.message();
    // The same failure again and again (a server that is down) is logged at 1, 2, 4, 8 ...
    // repetitions; every one is counted in the stats.
    if (msg == last_error) {
      ++same_error;
    } else {
      last_error = msg;
      same_error = 1;
    }
    if ((same_error & (same_error - 1)) == 0) {
      char b[32];
      std::snprintf(b, sizeof b, "%.1f", backoff_s);
      note(1,
           msg + " (failure " + std::to_string(same_error) + " in a row; retrying in " + b + " s)");
    }
    retry.expires_after(std::chrono::milliseconds(int64_t(backoff_s * 1000)));
    retry.async_wait([this](beast::error_code e) {
      if (!e) connect();
    });
  }
};

StreamClient::StreamClient(ClientOptions o) : impl_(std::make_unique<Impl>()) {
  impl_->u = parse_ws_url(o.url);
  if (o.queue_max == 0) o.queue_max = 1;
  impl_->o = std::move(o);
}

StreamClient::~StreamClient() {
  stop(0);
}

void StreamClient::start() {
  Impl& i = *impl_;
  if (i.thread.joinable()) return;
  i.work.emplace(asio::make_work_guard(i.io));
  asio::post(i.io, [&i] { i.connect(); });
  i.thread = std::thread([&i] { i.io.run(); });
}

void StreamClient::stop(double flush_s) {
  Impl& i = *impl_;
  if (!i.thread.joinable()) return;
  {
    std::unique_lock<std::mutex> l(i.m);
    i.cv.wait_for(l, std::chrono::milliseconds(int64_t(flush_s * 1000)), [&i] {
      return !i.st.connected || (i.queue.empty() && i.st.sent + i.st.dropped >= i.st.queued);
    });
  }
  std::mutex done_m;
  std::condition_variable done_cv;
  bool done = false;
  asio::post(i.io, [&] {
    i.stopping = true;
    i.retry.cancel();
    i.resolver.cancel();
    auto finish = [&] {
      std::lock_guard<std::mutex> l(done_m);
      done = true;
      done_cv.notify_all();
    };
    bool open = false;
    {
      std::lock_guard<std::mutex> l(i.m);
      open = i.st.connected;
    }
    if (i.ws && open) {
      beast::get_lowest_layer(*i.ws).expires_after(std::chrono::seconds(1));
      i.ws->async_close(websocket::close_code::normal, [&, finish](beast::error_code) {
        ++i.generation;
        finish();
      });
    } else {
      ++i.generation;
      if (i.ws) {
        beast::error_code ignored;
        beast::get_lowest_layer(*i.ws).socket().close(ignored);
      }
      finish();
    }
  });
  {
    std::unique_lock<std::mutex> l(done_m);
    done_cv.wait_for(l, std::chrono::milliseconds(1500), [&] { return done; });
  }
  i.work.reset();
  i.io.stop();
  i.thread.join();
  std::lock_guard<std::mutex> l(i.m);
  i.st.connected = false;
}

void StreamClient::send(std::string text) {
  Impl& i = *impl_;
  {
    std::lock_guard<std::mutex> l(i.m);
    i.st.queued++;
    if (i.queue.size() >= i.o.queue_max) {
      i.queue.pop_front();
      i.st.dropped++;
    }
    i.queue.push_back(std::move(text));
  }
  // One wake-up of the I/O thread per burst, not per message: the pump drains the queue.
  if (i.thread.joinable() && !i.kicked.exchange(true)) {
    asio::post(i.io, [&i] {
      i.kicked = false;
      i.pump(i.generation);
    });
  }
}

std::vector<std::string> StreamClient::take_received() {
  std::lock_guard<std::mutex> l(impl_->m);
  return std::exchange(impl_->received, {});
}

std::vector<LogLine> StreamClient::take_log() {
  std::lock_guard<std::mutex> l(impl_->m);
  return std::exchange(impl_->log, {});
}

ClientStats StreamClient::stats() const {
  std::lock_guard<std::mutex> l(impl_->m);
  return impl_->st;
}

const std::string& StreamClient::url() const {
  return impl_->o.url;
}

}  // namespace pelorus::signalk
