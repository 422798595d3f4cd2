#pragma once
// The browser viewer's server: HTTP for the page's files, a WebSocket (/ws) for the stream.
// One thread of its own runs every connection; the simulation thread only hands it snapshots
// and messages, and never waits for a client: each client is sent the newest snapshot when
// its last frame has gone (a slow client gets fewer frames, each bringing it up to date), and
// at most kMaxQueuedTexts text messages wait for it (older status lines are dropped first).
//
// Boost.Beast is included by web_server.cpp only.
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include "simulator/webview/frames.h"

namespace swarmanoid::webview {

inline constexpr std::size_t kMaxQueuedTexts = 64;

// A line a client sent (commands: docs/viewer.md), with who sent it.
struct ClientCommand {
  std::uint64_t client = 0;
  bool controls = false;  // whether that client controls the run
  std::string text;
};

class Server {
 public:
  struct Options {
    std::string host = "127.0.0.1";
    std::uint16_t port = 0;  // 0: any free port
    // The files it serves, by URL path ("/", "/viewer.js"): nothing else is reachable.
    std::map<std::string, std::string> files;
  };
  // Binds and starts serving. InputError naming the address when it cannot (a port in use).
  explicit Server(Options options);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  std::uint16_t Port() const;

  // --- From the simulation thread; none of these waits for a client. ---
  // A new scene (at start, after a reset): sent to every client, and to each one that
  // connects; frames from earlier scenes are not sent any more.
  void SetScene(std::string json, std::shared_ptr<const LookTable> looks);
  void Publish(std::shared_ptr<const Snapshot> snapshot);
  // A text message (JSON) for one client, or for all (client 0).
  void SendText(std::string json, std::uint64_t client = 0);
  // The next command, waiting at most `timeout`. False when none came.
  bool NextCommand(ClientCommand& command, std::chrono::milliseconds timeout);
  // "client 1 (127.0.0.1:40312)", or "" when nobody is connected.
  std::string ControllerName() const;
  std::size_t Clients() const;
  // Bytes of frames sent so far (all clients).
  std::uint64_t FrameBytesSent() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

// The page's files, read from `dir` (index.html, viewer.js, three.module.js). InputError
// naming what is missing.
std::map<std::string, std::string> LoadPageFiles(const std::string& dir);
// Where the page is: SWARMANOID_WEBVIEW_DIR, else the build's or the install's folder.
std::string PageDir();

}  // namespace swarmanoid::webview
