#include "common/hil/channel.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <thread>

namespace swarmanoid::hil {
namespace {

double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string Errno() { return std::strerror(errno); }

std::string Seconds(double s) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g s", s);
  return buffer;
}

// Milliseconds left until `deadline_s` for poll(), at least 0.
int PollMs(double deadline_s) {
  const double left = deadline_s - Now();
  if (left <= 0) return 0;
  return left > 3600.0 ? 3'600'000 : static_cast<int>(left * 1000.0) + 1;
}

sockaddr_in TcpAddress(const Endpoint& e) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(e.port);
  if (inet_pton(AF_INET, e.host.c_str(), &a.sin_addr) != 1)
    throw HilError("'" + e.host + "' is not a numeric IPv4 address");
  return a;
}

sockaddr_un UnixAddress(const Endpoint& e) {
  sockaddr_un a{};
  a.sun_family = AF_UNIX;
  if (e.path.size() + 1 > sizeof a.sun_path)
    throw HilError("the socket path '" + e.path + "' is longer than " + std::to_string(sizeof a.sun_path - 1) +
                   " characters");
  std::memcpy(a.sun_path, e.path.c_str(), e.path.size() + 1);
  return a;
}

}  // namespace

Endpoint Endpoint::Parse(const std::string& text) {
  Endpoint e;
  if (text.rfind("unix:", 0) == 0 || (!text.empty() && text[0] == '/')) {
    e.kind = Kind::kUnix;
    e.path = text.rfind("unix:", 0) == 0 ? text.substr(5) : text;
    if (e.path.empty()) throw HilError("'" + text + "': expected a socket path after unix:");
    return e;
  }
  std::string port_text = text;
  if (const auto colon = text.rfind(':'); colon != std::string::npos) {
    e.host = text.substr(0, colon);
    port_text = text.substr(colon + 1);
    if (e.host == "localhost") e.host = "127.0.0.1";
    in_addr probe{};
    if (inet_pton(AF_INET, e.host.c_str(), &probe) != 1)
      throw HilError("'" + text + "': expected a numeric IPv4 address (or localhost) before ':', found '" +
                     e.host + "'");
  }
  unsigned port = 0;
  auto [end, ec] = std::from_chars(port_text.data(), port_text.data() + port_text.size(), port);
  if (port_text.empty() || ec != std::errc() || end != port_text.data() + port_text.size() || port > 65535)
    throw HilError("'" + text + "': expected PORT, HOST:PORT (port 0 to 65535) or unix:PATH");
  e.port = static_cast<std::uint16_t>(port);
  return e;
}

std::string Endpoint::ToString() const {
  return kind == Kind::kUnix ? "unix:" + path : host + ":" + std::to_string(port);
}

// --- Channel ------------------------------------------------------------------------------------

Channel::Channel(int fd, std::string peer) : fd_(fd), peer_(std::move(peer)) {}

Channel::~Channel() { Close(); }

void Channel::Close() noexcept {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

void Channel::Send(MessageType type, const ByteWriter& payload, std::uint16_t version) {
  if (fd_ < 0) throw HilError(peer_ + ": the link is closed");
  if (payload.Size() > kMaxPayload) throw LogicError("HIL message of " + std::to_string(payload.Size()) + " bytes");
  FrameHeader header;
  header.version = version;
  header.type = static_cast<std::uint16_t>(type);
  header.length = static_cast<std::uint32_t>(payload.Size());
  std::vector<std::uint8_t> bytes(kHeaderSize + payload.Size());
  EncodeHeader(header, bytes.data());
  std::copy(payload.Buffer().begin(), payload.Buffer().end(), bytes.begin() + kHeaderSize);
  std::size_t sent = 0;
  while (sent < bytes.size()) {
    // MSG_NOSIGNAL: a peer that went away is an error here, not a SIGPIPE that kills us.
    const ssize_t n = ::send(fd_, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n < 0) {
      if (errno == EINTR) continue;
      if (errno == EPIPE || errno == ECONNRESET)
        throw HilError(peer_ + " closed the connection (while sending " + MessageName(type) + ")");
      throw HilError(peer_ + ": cannot send " + MessageName(type) + ": " + Errno());
    }
    sent += static_cast<std::size_t>(n);
  }
}

void Channel::SendErrorQuietly(const std::string& text) noexcept {
  try {
    ByteWriter w;
    EncodeError(text, w);
    Send(MessageType::kError, w);
  } catch (...) {
  }
}

void Channel::ReadExactly(std::uint8_t* data, std::size_t size, double deadline_s, double timeout_s,
                          const std::string& waiting_for) {
  std::size_t got = 0;
  while (got < size) {
    pollfd p{fd_, POLLIN, 0};
    const int ready = ::poll(&p, 1, PollMs(deadline_s));
    if (ready < 0) {
      if (errno == EINTR) continue;
      throw HilError(peer_ + ": poll failed: " + Errno());
    }
    if (ready == 0)
      throw HilError(peer_ + ": no answer within the time-out (" + Seconds(timeout_s) + ") while waiting for " +
                     waiting_for);
    const ssize_t n = ::recv(fd_, data + got, size - got, 0);
    if (n < 0) {
      if (errno == EINTR || errno == EAGAIN) continue;
      if (errno == ECONNRESET) throw HilError(peer_ + " closed the connection while we waited for " + waiting_for);
      throw HilError(peer_ + ": cannot receive: " + Errno());
    }
    if (n == 0) throw HilError(peer_ + " closed the connection while we waited for " + waiting_for);
    got += static_cast<std::size_t>(n);
  }
}

Frame Channel::Receive(double timeout_s, const std::string& waiting_for) {
  if (fd_ < 0) throw HilError(peer_ + ": the link is closed");
  const double deadline = Now() + timeout_s;
  std::uint8_t raw[kHeaderSize];
  ReadExactly(raw, kHeaderSize, deadline, timeout_s, waiting_for);
  const FrameHeader header = DecodeHeader(raw);
  if (header.magic != kMagic)
    throw HilError(peer_ + " is not speaking the swarmanoid HIL protocol (bad magic 0x" + [&] {
      char hex[16];
      std::snprintf(hex, sizeof hex, "%08x", header.magic);
      return std::string(hex);
    }() + ")");
  if (header.length > kMaxPayload)
    throw HilError(peer_ + " announced a message of " + std::to_string(header.length) +
                   " bytes (at most " + std::to_string(kMaxPayload) + ")");
  Frame frame;
  frame.version = header.version;
  frame.type = header.type;
  frame.payload.resize(header.length);
  if (header.length > 0) ReadExactly(frame.payload.data(), header.length, deadline, timeout_s, waiting_for);
  return frame;
}

Frame Channel::Expect(MessageType expected, double timeout_s, const std::string& waiting_for,
                      bool bye_allowed) {
  Frame frame = Receive(timeout_s, waiting_for);
  if (frame.type == static_cast<std::uint16_t>(MessageType::kError)) {
    ByteReader r(frame.payload, "Error message");
    throw HilError(peer_ + " reports: " + DecodeError(r));
  }
  if (frame.version != kProtocolVersion) {
    const std::string text = "HIL protocol version mismatch: " + peer_ + " speaks version " +
                             std::to_string(frame.version) + ", this side speaks version " +
                             std::to_string(kProtocolVersion) +
                             "; build the robot executable and the simulator from the same sources";
    SendErrorQuietly("HIL protocol version mismatch: this side speaks version " +
                     std::to_string(kProtocolVersion) + ", you speak version " + std::to_string(frame.version) +
                     "; build the robot executable and the simulator from the same sources");
    throw HilError(text);
  }
  if (frame.type == static_cast<std::uint16_t>(MessageType::kBye) && bye_allowed) return frame;
  if (frame.type != static_cast<std::uint16_t>(expected)) {
    const std::string text = "expected " + std::string(MessageName(expected)) + ", received " +
                             MessageName(frame.type) + " (type " + std::to_string(frame.type) + ")";
    SendErrorQuietly("protocol error: " + text);
    throw HilError(peer_ + ": protocol error: " + text);
  }
  return frame;
}

// --- Listener and Connect ---------------------------------------------------------------------

Listener::Listener(const Endpoint& endpoint) : bound_(endpoint) {
  const bool unix_socket = endpoint.kind == Endpoint::Kind::kUnix;
  fd_ = ::socket(unix_socket ? AF_UNIX : AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw HilError("cannot create a socket: " + Errno());
  int rc;
  if (unix_socket) {
    const sockaddr_un a = UnixAddress(endpoint);
    // Nothing is ever removed to make room: a path that exists (a file, or the socket of
    // another run, live or left over) is refused, and only the socket bound here is removed
    // at the end.
    struct stat existing {};
    if (::lstat(endpoint.path.c_str(), &existing) == 0) {
      ::close(fd_);
      fd_ = -1;
      throw HilError("cannot listen on " + endpoint.ToString() + ": the path exists (" +
                     (S_ISSOCK(existing.st_mode) ? "a socket: another run's, or one left by a run that was killed"
                                                 : "and is not a socket") +
                     "); remove it or choose another path");
    }
    rc = ::bind(fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a);
    struct stat bound {};
    if (rc == 0 && ::lstat(endpoint.path.c_str(), &bound) == 0) {
      socket_device_ = static_cast<std::uint64_t>(bound.st_dev);
      socket_inode_ = static_cast<std::uint64_t>(bound.st_ino);
    }
  } else {
    // Reuse: a port in TIME_WAIT from the last run must not block this one.
    const int one = 1;
    ::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    const sockaddr_in a = TcpAddress(endpoint);
    rc = ::bind(fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a);
  }
  if (rc != 0 || ::listen(fd_, 1) != 0) {
    const std::string error = Errno();
    ::close(fd_);
    fd_ = -1;
    RemoveOwnSocket();
    throw HilError("cannot listen on " + endpoint.ToString() + ": " + error);
  }
  if (!unix_socket && endpoint.port == 0) {
    sockaddr_in a{};
    socklen_t size = sizeof a;
    ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &size);
    bound_.port = ntohs(a.sin_port);
  }
}

Listener::~Listener() {
  if (fd_ >= 0) ::close(fd_);
  RemoveOwnSocket();
}

void Listener::RemoveOwnSocket() noexcept {
  // Only the socket this listener bound: the same file (device and inode), still a socket.
  if (socket_inode_ == 0) return;
  struct stat now {};
  if (::lstat(bound_.path.c_str(), &now) == 0 && S_ISSOCK(now.st_mode) &&
      static_cast<std::uint64_t>(now.st_dev) == socket_device_ && static_cast<std::uint64_t>(now.st_ino) == socket_inode_)
    ::unlink(bound_.path.c_str());
  socket_inode_ = 0;
}

std::unique_ptr<Channel> Listener::Accept(double timeout_s, const std::string& peer, const std::string& who) {
  const double deadline = Now() + timeout_s;
  for (;;) {
    pollfd p{fd_, POLLIN, 0};
    const int ready = ::poll(&p, 1, PollMs(deadline));
    if (ready < 0 && errno == EINTR) continue;
    if (ready < 0) throw HilError("cannot wait on " + bound_.ToString() + ": " + Errno());
    if (ready == 0)
      throw HilError("no " + who + " connected to " + bound_.ToString() + " within " + Seconds(timeout_s) +
                     " (start it with --hil " + bound_.ToString() + ")");
    const int fd = ::accept4(fd_, nullptr, nullptr, SOCK_CLOEXEC);
    if (fd < 0) {
      if (errno == EINTR || errno == ECONNABORTED) continue;
      throw HilError("cannot accept on " + bound_.ToString() + ": " + Errno());
    }
    if (bound_.kind == Endpoint::Kind::kTcp) {
      // Lock-step exchanges are small and latency-bound: no Nagle delay.
      const int one = 1;
      ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    }
    return std::make_unique<Channel>(fd, peer);
  }
}

std::unique_ptr<Channel> Connect(const Endpoint& endpoint, double retry_s, const std::string& peer) {
  const bool unix_socket = endpoint.kind == Endpoint::Kind::kUnix;
  if (!unix_socket && endpoint.port == 0) throw HilError("cannot connect to port 0: name the simulator's port");
  const double deadline = Now() + retry_s;
  std::string last_error;
  for (;;) {
    const int fd = ::socket(unix_socket ? AF_UNIX : AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (fd < 0) throw HilError("cannot create a socket: " + Errno());
    int rc;
    if (unix_socket) {
      const sockaddr_un a = UnixAddress(endpoint);
      rc = ::connect(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a);
    } else {
      const sockaddr_in a = TcpAddress(endpoint);
      rc = ::connect(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a);
    }
    if (rc == 0) {
      if (!unix_socket) {
        const int one = 1;
        ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
      }
      return std::make_unique<Channel>(fd, peer);
    }
    const int error = errno;
    last_error = std::strerror(error);
    ::close(fd);
    // Nothing listens yet (or the socket file is not there yet): try again until the deadline.
    const bool retry = error == ECONNREFUSED || error == ENOENT || error == EAGAIN || error == ETIMEDOUT;
    if (!retry || Now() >= deadline)
      throw HilError("cannot connect to " + peer + " at " + endpoint.ToString() + ": " + last_error +
                     (retry ? " (retried for " + Seconds(retry_s) + ")" : ""));
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

}  // namespace swarmanoid::hil
