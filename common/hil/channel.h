#pragma once
// The HIL link: framed messages (protocol.h) over a stream socket, TCP or Unix-domain, with
// time-outs. POSIX sockets only (Linux on both the build machine and the robot's board); no
// name resolution, so that the robot's static executable needs no NSS libraries: hosts are
// numeric IPv4 addresses, or "localhost".
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "common/hil/protocol.h"
#include "common/hil/wire.h"

namespace swarmanoid::hil {

// Where a link listens or connects.
//   "5000"             TCP, 127.0.0.1 port 5000 (the default host is loopback)
//   "10.0.0.2:5000"    TCP, that IPv4 address
//   "unix:/tmp/fb0"    a Unix-domain socket at that path (also: any text starting with '/')
struct Endpoint {
  enum class Kind { kTcp, kUnix };
  Kind kind = Kind::kTcp;
  std::string host = "127.0.0.1";  // numeric IPv4
  std::uint16_t port = 0;          // TCP port; 0 = any free one (listening only)
  std::string path;                // Unix-domain socket path

  // HilError naming `text` when it is none of the forms above.
  static Endpoint Parse(const std::string& text);
  std::string ToString() const;  // "127.0.0.1:5000" or "unix:/tmp/fb0"
};

// One received frame.
struct Frame {
  std::uint16_t version = 0;
  std::uint16_t type = 0;
  std::vector<std::uint8_t> payload;
};

// A connected socket carrying frames. Every fault is a HilError that starts with the peer's
// description ("robot fb0 (127.0.0.1:5000)"), so the user knows which link failed.
class Channel {
 public:
  Channel(int fd, std::string peer);
  ~Channel();
  Channel(const Channel&) = delete;
  Channel& operator=(const Channel&) = delete;

  const std::string& Peer() const { return peer_; }
  void SetPeer(std::string peer) { peer_ = std::move(peer); }

  // Sends one frame (version: tests send other versions on purpose).
  void Send(MessageType type, const ByteWriter& payload, std::uint16_t version = kProtocolVersion);
  // Sends an Error frame, ignoring a link that is already gone (best effort before closing).
  void SendErrorQuietly(const std::string& text) noexcept;
  // Waits up to `timeout_s` for one whole frame. `waiting_for` says what was expected, for the
  // time-out message ("the Actuators of tick 12"). A closed link or a bad magic is a HilError.
  Frame Receive(double timeout_s, const std::string& waiting_for);
  // Receive, then the checks both sides make: a peer's Error becomes a HilError carrying its
  // text; another protocol version is answered with Error and refused; a Bye is returned only
  // when `bye_allowed`; any other type than `expected` is a fault.
  Frame Expect(MessageType expected, double timeout_s, const std::string& waiting_for,
               bool bye_allowed = false);
  void Close() noexcept;

 private:
  void ReadExactly(std::uint8_t* data, std::size_t size, double deadline_s, double timeout_s,
                   const std::string& waiting_for);

  int fd_ = -1;
  std::string peer_;
};

// A listening socket (the simulator's side: one per HIL robot). A Unix-domain path must not
// exist yet (nothing is unlinked to make room); the socket bound is removed at the end, and
// nothing else.
class Listener {
 public:
  explicit Listener(const Endpoint& endpoint);
  ~Listener();
  Listener(const Listener&) = delete;
  Listener& operator=(const Listener&) = delete;

  // The endpoint actually bound (with the port chosen when 0 was asked).
  const Endpoint& Bound() const { return bound_; }
  // Waits up to `timeout_s` for one connection.
  std::unique_ptr<Channel> Accept(double timeout_s, const std::string& peer, const std::string& who);

 private:
  void RemoveOwnSocket() noexcept;

  int fd_ = -1;
  Endpoint bound_;
  std::uint64_t socket_device_ = 0, socket_inode_ = 0;  // the Unix-domain socket bound, if any
};

// Connects to `endpoint`, retrying for up to `retry_s` while nothing listens there yet (the
// simulator may still be loading).
std::unique_ptr<Channel> Connect(const Endpoint& endpoint, double retry_s, const std::string& peer);

}  // namespace swarmanoid::hil
