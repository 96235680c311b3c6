#include "sources.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace pelorus::nmea_plugin {

using pelorus::nmea::LineSplitter;

namespace {

std::string errno_text() {
  return std::strerror(errno);
}

void emit(LineSplitter& split, std::string_view bytes, bool datagram,
          std::vector<SourceLine>& out) {
  std::vector<LineSplitter::Line> lines;
  split.feed(bytes, lines);
  if (datagram) {
    // A datagram is complete by itself; a missing final newline is common.
    if (auto tail = split.finish()) lines.push_back(std::move(*tail));
  }
  for (auto& l : lines) {
    if (l.text.empty() && !l.overflow) continue;
    out.push_back(SourceLine{std::move(l.text), l.overflow});
  }
}

in_addr resolve_ipv4(const std::string& host, const char* what) {
  in_addr a{};
  if (host.empty()) {
    a.s_addr = htonl(INADDR_ANY);
    return a;
  }
  if (inet_pton(AF_INET, host.c_str(), &a) == 1) return a;
  addrinfo hints{}, *res = nullptr;
  hints.ai_family = AF_INET;
  if (getaddrinfo(host.c_str(), nullptr, &hints, &res) != 0 || !res) {
    throw std::runtime_error(std::string(what) + " '" + host + "' is not an IPv4 address or host");
  }
  a = reinterpret_cast<sockaddr_in*>(res->ai_addr)->sin_addr;
  freeaddrinfo(res);
  return a;
}

class UdpSource : public Source {
 public:
  explicit UdpSource(const SourceConfig& c) : c_(c) {}
  ~UdpSource() override { close(); }
  void open() override {
    fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    if (fd_ < 0) throw std::runtime_error("udp socket: " + errno_text());
    int one = 1;
    // Several programs on a bridge PC listen to the same NMEA port.
    ::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    ::setsockopt(fd_, SOL_SOCKET, SO_REUSEPORT, &one, sizeof one);
    ::setsockopt(fd_, SOL_SOCKET, SO_BROADCAST, &one, sizeof one);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(static_cast<uint16_t>(c_.port));
    // Multicast: bind the group address (or any) so only that group arrives.
    addr.sin_addr = c_.multicast_group.empty()
                        ? resolve_ipv4(c_.host, "host")
                        : resolve_ipv4(c_.multicast_group, "multicast_group");
    if (::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
      throw std::runtime_error("udp bind " + describe() + ": " + errno_text());
    }
    if (!c_.multicast_group.empty()) {
      ip_mreq m{};
      m.imr_multiaddr = resolve_ipv4(c_.multicast_group, "multicast_group");
      m.imr_interface = resolve_ipv4(c_.interface_addr, "interface");
      if (!IN_MULTICAST(ntohl(m.imr_multiaddr.s_addr))) {
        throw std::runtime_error("multicast_group '" + c_.multicast_group +
                                 "' is not a multicast address");
      }
      if (::setsockopt(fd_, IPPROTO_IP, IP_ADD_MEMBERSHIP, &m, sizeof m) != 0) {
        throw std::runtime_error("join multicast " + c_.multicast_group + ": " + errno_text());
      }
    }
  }
  void poll(int64_t, std::vector<SourceLine>& out) override {
    char buf[65536];
    for (int i = 0; i < c_.max_lines_per_poll; ++i) {
      ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
      if (n < 0) {
        if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return;
        throw std::runtime_error("udp receive on " + describe() + ": " + errno_text());
      }
      emit(split_, std::string_view(buf, static_cast<size_t>(n)), true, out);
    }
  }
  void close() override {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }
  std::string describe() const override {
    return "udp://" + (c_.multicast_group.empty() ? c_.host : c_.multicast_group) + ":" +
           std::to_string(c_.port);
  }

 private:
  SourceConfig c_;
  int fd_ = -1;
  LineSplitter split_;
};

class TcpSource : public Source {
 public:
  explicit TcpSource(const SourceConfig& c) : c_(c) {}
  ~TcpSource() override { close(); }
  void open() override {
    addr_ = resolve_ipv4(c_.host, "host");  // fail early on a bad host name
  }
  void poll(int64_t now_ns, std::vector<SourceLine>& out) override {
    if (fd_ < 0) {
      if (now_ns < next_try_ns_) return;
      next_try_ns_ = now_ns + static_cast<int64_t>(c_.reconnect_s * 1e9);
      connect_now();
      return;
    }
    if (connecting_) {
      pollfd pfd{fd_, POLLOUT, 0};
      if (::poll(&pfd, 1, 0) <= 0) return;  // connect still in progress
      int err = 0;
      socklen_t len = sizeof err;
      ::getsockopt(fd_, SOL_SOCKET, SO_ERROR, &err, &len);
      if (err != 0) {
        drop();
        return;
      }
      connecting_ = false;
      if (!c_.tcp_init.empty()) ::send(fd_, c_.tcp_init.data(), c_.tcp_init.size(), MSG_NOSIGNAL);
    }
    char buf[16384];
    for (int i = 0; i < 64; ++i) {
      ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
      if (n == 0) {
        drop();
        return;
      }
      if (n < 0) {
        if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return;
        if (errno == ENOTCONN) return;  // still connecting
        drop();
        return;
      }
      emit(split_, std::string_view(buf, static_cast<size_t>(n)), false, out);
    }
  }
  void close() override {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }
  std::string describe() const override {
    return "tcp://" + c_.host + ":" + std::to_string(c_.port);
  }

 private:
  void connect_now() {
    fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    if (fd_ < 0) throw std::runtime_error("tcp socket: " + errno_text());
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<uint16_t>(c_.port));
    a.sin_addr = addr_;
    int r = ::connect(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a);
    if (r != 0 && errno != EINPROGRESS) {
      drop();
      return;
    }
    connecting_ = true;
    split_ = LineSplitter();
  }
  void drop() {
    close();
    connecting_ = false;
  }
  SourceConfig c_;
  in_addr addr_{};
  int fd_ = -1;
  bool connecting_ = false;
  int64_t next_try_ns_ = 0;
  LineSplitter split_;
};

speed_t baud_constant(int baud) {
  switch (baud) {
    case 4800:
      return B4800;
    case 9600:
      return B9600;
    case 19200:
      return B19200;
    case 38400:
      return B38400;
    case 57600:
      return B57600;
    case 115200:
      return B115200;
  }
  throw std::runtime_error("baud " + std::to_string(baud) +
                           " not supported (4800, 9600, 19200, 38400, 57600, 115200)");
}

class SerialSource : public Source {
 public:
  explicit SerialSource(const SourceConfig& c) : c_(c) {}
  ~SerialSource() override { close(); }
  void open() override {
    speed_t sp = baud_constant(c_.baud);
    fd_ = ::open(c_.device.c_str(), O_RDONLY | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
    if (fd_ < 0) throw std::runtime_error("open serial '" + c_.device + "': " + errno_text());
    termios t{};
    if (::tcgetattr(fd_, &t) == 0) {
      ::cfmakeraw(&t);
      ::cfsetispeed(&t, sp);
      ::cfsetospeed(&t, sp);
      t.c_cflag |= CLOCAL | CREAD;
      ::tcsetattr(fd_, TCSANOW, &t);
    }  // not a tty (e.g. a FIFO in tests): read it as it is
  }
  void poll(int64_t, std::vector<SourceLine>& out) override {
    char buf[4096];
    for (int i = 0; i < 64; ++i) {
      ssize_t n = ::read(fd_, buf, sizeof buf);
      if (n <= 0) return;
      emit(split_, std::string_view(buf, static_cast<size_t>(n)), false, out);
    }
  }
  void close() override {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }
  std::string describe() const override { return "serial://" + c_.device; }

 private:
  SourceConfig c_;
  int fd_ = -1;
  LineSplitter split_;
};

// Releases timed items by their recorded time relative to the first one.
class Pacer {
 public:
  explicit Pacer(const SourceConfig& c) : c_(c) {}
  // Decides whether an item with time `t` (nullopt = untimed) is due.
  bool due(int64_t now_ns, std::optional<double> t) {
    if (!started_) {
      started_ = true;
      start_ns_ = now_ns;
    }
    double elapsed = static_cast<double>(now_ns - start_ns_) * 1e-9;
    if (c_.replay == "all") return true;
    if (c_.replay == "rate") return static_cast<double>(released_) < elapsed * c_.lines_per_s + 1;
    if (!t) return true;  // untimed lines follow the previous timed one
    if (!t0_) t0_ = *t;
    double rel = *t - *t0_;
    if (rel < -43200.0) rel += 86400.0;  // UTC time of day wrapped past midnight
    return rel <= elapsed * c_.speed + 1e-9;
  }
  void released() { ++released_; }
  void restart() {
    started_ = false;
    t0_.reset();
    released_ = 0;
  }

 private:
  SourceConfig c_;
  bool started_ = false;
  int64_t start_ns_ = 0;
  std::optional<double> t0_;
  uint64_t released_ = 0;
};

class FileSource : public Source {
 public:
  explicit FileSource(const SourceConfig& c) : c_(c), pacer_(c) {}
  void open() override {
    in_.open(c_.path, std::ios::binary);
    if (!in_) throw std::runtime_error("cannot open NMEA log '" + c_.path + "'");
  }
  void poll(int64_t now_ns, std::vector<SourceLine>& out) override {
    for (int i = 0; i < c_.max_lines_per_poll; ++i) {
      if (!pending_) {
        std::string l;
        if (!std::getline(in_, l)) {
          if (c_.loop && ever_read_) {
            in_.clear();
            in_.seekg(0);
            pacer_.restart();
            ever_read_ = false;
            continue;
          }
          done_ = true;
          return;
        }
        ever_read_ = true;
        if (!l.empty() && l.back() == '\r') l.pop_back();
        bool epoch = false;
        auto t = line_time_s(l, epoch);
        if (t) {
          if (kind_epoch_ && *kind_epoch_ != epoch) t.reset();  // mixed clocks: don't pace on it
          if (!kind_epoch_) kind_epoch_ = epoch;
        }
        pending_ = Pending{std::move(l), t};
      }
      if (!pacer_.due(now_ns, pending_->t)) return;
      pacer_.released();
      bool overflow = pending_->text.size() > nmea::kMaxLineLength + 2;
      out.push_back(SourceLine{std::move(pending_->text), overflow});
      pending_.reset();
    }
  }
  bool finished() const override { return done_; }
  std::string describe() const override { return "file://" + c_.path; }

 private:
  struct Pending {
    std::string text;
    std::optional<double> t;
  };
  SourceConfig c_;
  Pacer pacer_;
  std::ifstream in_;
  std::optional<Pending> pending_;
  std::optional<bool> kind_epoch_;
  bool done_ = false;
  bool ever_read_ = false;
};

class PcapSource : public Source {
 public:
  explicit PcapSource(const SourceConfig& c) : c_(c), pacer_(c) {}
  void open() override { reader_->open(c_.path); }
  void poll(int64_t now_ns, std::vector<SourceLine>& out) override {
    for (int i = 0; i < c_.max_lines_per_poll; ++i) {
      if (!pending_) {
        pending_ = reader_->next(static_cast<uint16_t>(c_.port));
        if (!pending_) {
          if (c_.loop && reader_->packets() > 0) {
            reader_ = std::make_unique<PcapUdpReader>();
            reader_->open(c_.path);
            pacer_.restart();
            continue;
          }
          done_ = true;
          return;
        }
      }
      double t = static_cast<double>(pending_->stamp_ns) * 1e-9;
      if (!pacer_.due(now_ns, t)) return;
      pacer_.released();
      emit(split_, pending_->payload, true, out);
      pending_.reset();
    }
  }
  bool finished() const override { return done_; }
  std::string describe() const override {
    return "pcap://" + c_.path + " (udp port " + std::to_string(c_.port) + ")";
  }

 private:
  SourceConfig c_;
  Pacer pacer_;
  std::unique_ptr<PcapUdpReader> reader_ = std::make_unique<PcapUdpReader>();
  std::optional<UdpDatagram> pending_;
  LineSplitter split_;
  bool done_ = false;
};

}  // namespace

std::optional<double> line_time_s(const std::string& line, bool& epoch) {
  auto p = nmea::parse_sentence(line);
  if (!p.sentence) return std::nullopt;
  const auto& s = *p.sentence;
  if (s.tag_block && s.tag_block->unix_time_s) {
    epoch = true;
    return static_cast<double>(*s.tag_block->unix_time_s);
  }
  int idx = -1;
  if (s.formatter == "GGA" || s.formatter == "RMC" || s.formatter == "ZDA" ||
      s.formatter == "GNS" || s.formatter == "GBS")
    idx = 0;
  else if (s.formatter == "GLL")
    idx = 4;
  if (idx < 0 || static_cast<size_t>(idx) >= s.fields.size()) return std::nullopt;
  const std::string& v = s.fields[static_cast<size_t>(idx)];
  if (v.size() < 6) return std::nullopt;
  for (int k = 0; k < 6; ++k)
    if (v[static_cast<size_t>(k)] < '0' || v[static_cast<size_t>(k)] > '9') return std::nullopt;
  double sec = std::atof(v.c_str() + 4);
  epoch = false;
  return ((v[0] - '0') * 10 + (v[1] - '0')) * 3600.0 + ((v[2] - '0') * 10 + (v[3] - '0')) * 60.0 +
         sec;
}

std::unique_ptr<Source> make_source(const SourceConfig& c) {
  if (c.port < 0 || c.port > 65535)
    throw std::runtime_error("port " + std::to_string(c.port) + " not in 0..65535");
  if (c.kind == "udp") return std::make_unique<UdpSource>(c);
  if (c.kind == "tcp") {
    if (c.host.empty() || c.host == "0.0.0.0") throw std::runtime_error("source tcp needs 'host'");
    return std::make_unique<TcpSource>(c);
  }
  if (c.kind == "serial") {
    if (c.device.empty()) throw std::runtime_error("source serial needs 'device'");
    return std::make_unique<SerialSource>(c);
  }
  if (c.kind == "file" || c.kind == "pcap") {
    if (c.path.empty()) throw std::runtime_error("source " + c.kind + " needs 'path'");
    if (c.replay != "timestamps" && c.replay != "rate" && c.replay != "all") {
      throw std::runtime_error("replay '" + c.replay + "' is not timestamps, rate or all");
    }
    if (c.kind == "file") return std::make_unique<FileSource>(c);
    return std::make_unique<PcapSource>(c);
  }
  throw std::runtime_error("source '" + c.kind + "' is not udp, tcp, serial, file or pcap");
}

}  // namespace pelorus::nmea_plugin
