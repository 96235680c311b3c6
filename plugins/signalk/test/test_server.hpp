// A small WebSocket server for the signalk tests (Boost.Beast, synchronous, one connection at
// a time): answers the upgrade with a chosen HTTP status, sends a list of messages, records
// the Authorization header and every message it receives.
#pragma once

// clang-format off
#include <utility>
// clang-format on

#include <atomic>
#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <chrono>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace signalk_test {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;

// Accepts one connection at a time on 127.0.0.1:<ephemeral>; answers the upgrade with
// `status` (101 = accept) and records the Authorization header and every text message.
struct TestServer {
  asio::io_context io;
  tcp::acceptor acc{io, tcp::endpoint(asio::ip::make_address("127.0.0.1"), 0)};
  std::thread th;
  std::mutex m;
  std::vector<std::string> messages;
  std::string authorization;
  int status = 101;
  std::atomic<bool> done{false};
  std::vector<std::string> greet;

  explicit TestServer(int st, std::vector<std::string> to_send = {})
      : status(st), greet(std::move(to_send)) {
    th = std::thread([this] {
      while (!done) {
        beast::error_code ec;
        tcp::socket s(io);
        acc.accept(s, ec);
        if (ec || done) break;
        beast::flat_buffer buf;
        http::request<http::string_body> req;
        http::read(s, buf, req, ec);
        if (ec) continue;
        {
          std::lock_guard<std::mutex> l(m);
          authorization = std::string(req[http::field::authorization]);
        }
        if (status != 101) {
          http::response<http::string_body> res{static_cast<http::status>(status), req.version()};
          res.body() = "no";
          res.prepare_payload();
          http::write(s, res, ec);
          continue;
        }
        websocket::stream<tcp::socket> ws(std::move(s));
        ws.accept(req, ec);
        if (ec) continue;
        for (const auto& g : greet) ws.write(asio::buffer(g), ec);
        for (;;) {
          beast::flat_buffer b;
          ws.read(b, ec);
          if (ec) break;
          std::lock_guard<std::mutex> l(m);
          messages.push_back(beast::buffers_to_string(b.data()));
        }
      }
    });
  }
  ~TestServer() {
    done = true;
    beast::error_code ec;
    // Wake the accept with a throwaway connection.
    tcp::socket s(io);
    s.connect(acc.local_endpoint(), ec);
    th.join();
  }
  std::string url() const {
    return "ws://127.0.0.1:" + std::to_string(acc.local_endpoint().port()) + "/signalk/v1/stream";
  }
  size_t count() {
    std::lock_guard<std::mutex> l(m);
    return messages.size();
  }
};

template <class F>
bool eventually(F f) {
  for (int i = 0; i < 500; ++i) {
    if (f()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return f();
}

}  // namespace signalk_test
