#include "simulator/webview/web_server.h"

#include <atomic>
#include <condition_variable>
#include <deque>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

#include <utility>  // before Boost 1.74's asio, which uses std::exchange without it

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include "common/utility/errors.h"

#ifndef SWARMANOID_WEBVIEW_BUILD_DIR
#define SWARMANOID_WEBVIEW_BUILD_DIR ""
#endif
#ifndef SWARMANOID_WEBVIEW_INSTALL_DIR
#define SWARMANOID_WEBVIEW_INSTALL_DIR ""
#endif

namespace swarmanoid::webview {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace asio = boost::asio;
using tcp = asio::ip::tcp;

namespace {

std::string ContentType(const std::string& path) {
  auto ends = [&](const char* s) {
    const std::string e(s);
    return path.size() >= e.size() && path.compare(path.size() - e.size(), e.size(), e) == 0;
  };
  if (ends(".js")) return "text/javascript; charset=utf-8";
  if (ends(".css")) return "text/css; charset=utf-8";
  if (ends(".png")) return "image/png";
  return "text/html; charset=utf-8";
}

class WsSession;

}  // namespace

struct Server::Impl {
  Options options;
  asio::io_context ioc;
  tcp::acceptor acceptor{ioc};
  std::thread thread;
  std::uint16_t port = 0;

  // The io thread's: the sessions (by id; the lowest controls), the scene, the newest snapshot.
  std::map<std::uint64_t, std::shared_ptr<WsSession>> sessions;
  std::string scene_json;
  std::shared_ptr<const LookTable> looks;
  std::shared_ptr<const Snapshot> latest;
  std::uint64_t scene = 0;

  std::mutex command_mutex;
  std::condition_variable command_ready;
  std::deque<ClientCommand> commands;
  std::atomic<std::uint64_t> next_id{1};
  std::atomic<std::uint64_t> bytes_sent{0};
  mutable std::mutex info_mutex;
  std::string controller_name;
  std::size_t clients = 0;

  void Accept();
  void Register(const std::shared_ptr<WsSession>& s);
  void Unregister(std::uint64_t id);
  void UpdateInfo();
  void Command(std::uint64_t id, std::string text) {
    {
      std::lock_guard lock(command_mutex);
      // A flood of commands is not queued without bound either.
      if (commands.size() >= 1024) commands.pop_front();
      const bool controls = !sessions.empty() && sessions.begin()->first == id;
      commands.push_back({id, controls, std::move(text)});
    }
    command_ready.notify_one();
  }
};

namespace {

class WsSession : public std::enable_shared_from_this<WsSession> {
 public:
  WsSession(Server::Impl& server, tcp::socket socket, std::uint64_t id)
      : server_(server), ws_(std::move(socket)), id_(id) {}

  void Start(http::request<http::string_body> request) {
    beast::error_code ec;
    const auto remote = beast::get_lowest_layer(ws_).socket().remote_endpoint(ec);
    name_ = "client " + std::to_string(id_) + " (" + (ec ? std::string("?") : remote.address().to_string() + ":" + std::to_string(remote.port())) + ")";
    ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    ws_.read_message_max(64 * 1024);
    ws_.async_accept(request, [self = shared_from_this()](beast::error_code ec) {
      if (ec) return;
      self->server_.Register(self);
      self->Read();
    });
  }

  std::uint64_t Id() const { return id_; }
  const std::string& Name() const { return name_; }

  void NewScene() {
    view_.Clear();
    texts_.clear();
    Text(server_.scene_json);
  }
  void Text(std::string text) {
    if (texts_.size() >= kMaxQueuedTexts) texts_.pop_front();
    texts_.push_back(std::move(text));
    Write();
  }
  // Sends what is due: queued texts first, then the newest snapshot if this client lacks it.
  void Write() {
    if (writing_ || closed_) return;
    if (!texts_.empty()) {
      out_ = std::move(texts_.front());
      texts_.pop_front();
      ws_.text(true);
    } else {
      const auto& latest = server_.latest;
      if (!latest || latest == sent_ || latest->scene != server_.scene || !server_.looks) return;
      out_.clear();
      EncodeFrame(*latest, *server_.looks, view_, false, out_);
      sent_ = latest;
      server_.bytes_sent += out_.size();
      ws_.binary(true);
    }
    writing_ = true;
    ws_.async_write(asio::buffer(out_), [self = shared_from_this()](beast::error_code ec, std::size_t) {
      self->writing_ = false;
      if (ec) return self->Close();
      self->Write();
    });
  }

 private:
  void Read() {
    ws_.async_read(in_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (ec) return self->Close();
      self->server_.Command(self->id_, beast::buffers_to_string(self->in_.data()));
      self->in_.consume(self->in_.size());
      self->Read();
    });
  }
  void Close() {
    if (closed_) return;
    closed_ = true;
    server_.Unregister(id_);
  }

  Server::Impl& server_;
  websocket::stream<beast::tcp_stream> ws_;
  std::uint64_t id_;
  std::string name_;
  beast::flat_buffer in_;
  std::deque<std::string> texts_;
  std::string out_;
  bool writing_ = false, closed_ = false;
  ClientView view_;
  std::shared_ptr<const Snapshot> sent_;
};

class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(Server::Impl& server, tcp::socket socket) : server_(server), stream_(std::move(socket)) {}
  void Read() {
    request_ = {};
    stream_.expires_after(std::chrono::seconds(30));
    http::async_read(stream_, buffer_, request_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (ec) return;
      self->Handle();
    });
  }

 private:
  void Handle() {
    if (websocket::is_upgrade(request_)) {
      // Only the page's own origin may open the stream: another site open in the same browser
      // must not steer the run (a browser always sends Origin; other clients may omit it).
      const std::string origin(request_[http::field::origin]);
      const std::string host(request_[http::field::host]);
      if (request_.target() != "/ws" || (!origin.empty() && origin != "http://" + host))
        return Respond(http::status::forbidden, "the stream is at /ws, for the page of this server only\n", "text/plain");
      stream_.expires_never();
      auto session = std::make_shared<WsSession>(server_, stream_.release_socket(), server_.next_id++);
      session->Start(std::move(request_));
      return;
    }
    if (request_.method() != http::verb::get && request_.method() != http::verb::head)
      return Respond(http::status::method_not_allowed, "GET only\n", "text/plain");
    std::string path(request_.target());
    path = path.substr(0, path.find('?'));
    auto it = server_.options.files.find(path);
    if (it == server_.options.files.end()) return Respond(http::status::not_found, "not found\n", "text/plain");
    Respond(http::status::ok, it->second, ContentType(path == "/" ? "/index.html" : path));
  }
  void Respond(http::status status, const std::string& body, const std::string& type) {
    auto response = std::make_shared<http::response<http::string_body>>(status, request_.version());
    response->set(http::field::server, "swarmanoid");
    response->set(http::field::content_type, type);
    response->set(http::field::cache_control, "no-store");
    response->keep_alive(request_.keep_alive());
    if (request_.method() != http::verb::head) response->body() = body;
    response->prepare_payload();
    if (request_.method() == http::verb::head) response->content_length(body.size());
    http::async_write(stream_, *response, [self = shared_from_this(), response](beast::error_code ec, std::size_t) {
      if (ec || !response->keep_alive()) {
        beast::error_code ignored;
        self->stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
        return;
      }
      self->Read();
    });
  }

  Server::Impl& server_;
  beast::tcp_stream stream_;
  beast::flat_buffer buffer_;
  http::request<http::string_body> request_;
};

}  // namespace

void Server::Impl::Accept() {
  acceptor.async_accept([this](beast::error_code ec, tcp::socket socket) {
    if (ec == asio::error::operation_aborted) return;
    if (!ec) std::make_shared<HttpSession>(*this, std::move(socket))->Read();
    Accept();
  });
}

void Server::Impl::Register(const std::shared_ptr<WsSession>& s) {
  sessions.emplace(s->Id(), s);
  UpdateInfo();
  if (!scene_json.empty()) s->NewScene();
  s->Text("{\"type\":\"hello\",\"client\":" + std::to_string(s->Id()) + ",\"name\":\"" + s->Name() + "\"}");
}

void Server::Impl::Unregister(std::uint64_t id) {
  sessions.erase(id);
  UpdateInfo();
}

void Server::Impl::UpdateInfo() {
  std::lock_guard lock(info_mutex);
  clients = sessions.size();
  controller_name = sessions.empty() ? "" : sessions.begin()->second->Name();
}

Server::Server(Options options) : impl_(std::make_unique<Impl>()) {
  impl_->options = std::move(options);
  const std::string where = impl_->options.host + ":" + std::to_string(impl_->options.port);
  beast::error_code ec;
  const auto address = asio::ip::make_address(impl_->options.host, ec);
  if (ec) throw InputError("--serve " + where + ": '" + impl_->options.host + "' is not an IP address");
  const tcp::endpoint endpoint(address, impl_->options.port);
  auto fail = [&](const char* what) {
    throw InputError("--serve " + where + ": cannot " + what + ": " + ec.message() +
                     (ec == asio::error::address_in_use ? " (another program listens there: choose another port)" : ""));
  };
  impl_->acceptor.open(endpoint.protocol(), ec);
  if (ec) fail("open a socket");
  impl_->acceptor.set_option(asio::socket_base::reuse_address(true), ec);
  impl_->acceptor.bind(endpoint, ec);
  if (ec) fail("listen");
  impl_->acceptor.listen(asio::socket_base::max_listen_connections, ec);
  if (ec) fail("listen");
  impl_->port = impl_->acceptor.local_endpoint().port();
  impl_->Accept();
  impl_->thread = std::thread([this] { impl_->ioc.run(); });
}

Server::~Server() {
  asio::post(impl_->ioc, [this] {
    beast::error_code ec;
    impl_->acceptor.close(ec);
    impl_->sessions.clear();
    impl_->ioc.stop();
  });
  impl_->thread.join();
}

std::uint16_t Server::Port() const { return impl_->port; }

void Server::SetScene(std::string json, std::shared_ptr<const LookTable> looks) {
  asio::post(impl_->ioc, [impl = impl_.get(), json = std::move(json), looks = std::move(looks)]() mutable {
    impl->scene_json = std::move(json);
    impl->looks = std::move(looks);
    impl->latest.reset();
    ++impl->scene;
    for (auto& [id, s] : impl->sessions) s->NewScene();
  });
}

void Server::Publish(std::shared_ptr<const Snapshot> snapshot) {
  asio::post(impl_->ioc, [impl = impl_.get(), snapshot = std::move(snapshot)]() mutable {
    impl->latest = std::move(snapshot);
    for (auto& [id, s] : impl->sessions) s->Write();
  });
}

void Server::SendText(std::string json, std::uint64_t client) {
  asio::post(impl_->ioc, [impl = impl_.get(), json = std::move(json), client]() mutable {
    for (auto& [id, s] : impl->sessions)
      if (client == 0 || id == client) s->Text(json);
  });
}

bool Server::NextCommand(ClientCommand& command, std::chrono::milliseconds timeout) {
  std::unique_lock lock(impl_->command_mutex);
  if (!impl_->command_ready.wait_for(lock, timeout, [&] { return !impl_->commands.empty(); })) return false;
  command = std::move(impl_->commands.front());
  impl_->commands.pop_front();
  return true;
}

std::string Server::ControllerName() const {
  std::lock_guard lock(impl_->info_mutex);
  return impl_->controller_name;
}

std::size_t Server::Clients() const {
  std::lock_guard lock(impl_->info_mutex);
  return impl_->clients;
}

std::uint64_t Server::FrameBytesSent() const { return impl_->bytes_sent; }

std::map<std::string, std::string> LoadPageFiles(const std::string& dir) {
  std::map<std::string, std::string> files;
  for (const char* name : {"index.html", "viewer.js", "three.module.js", "OrbitControls.js"}) {
    const std::filesystem::path path = std::filesystem::path(dir) / name;
    std::ifstream in(path, std::ios::binary);
    if (!in)
      throw InputError("the viewer's page is incomplete: cannot read " + path.string() +
                       (std::string(name).find(".js") != std::string::npos && std::string(name) != "viewer.js" ? " (three.js comes from npm: run scripts/setup, then rebuild)" : ""));
    std::ostringstream text;
    text << in.rdbuf();
    files["/" + std::string(name)] = text.str();
  }
  files["/"] = files["/index.html"];
  return files;
}

std::string PageDir() {
  if (const char* env = std::getenv("SWARMANOID_WEBVIEW_DIR"); env && *env) return env;
  std::error_code ec;
  for (const char* dir : {SWARMANOID_WEBVIEW_BUILD_DIR, SWARMANOID_WEBVIEW_INSTALL_DIR})
    if (*dir && std::filesystem::exists(std::filesystem::path(dir) / "index.html", ec)) return dir;
  return SWARMANOID_WEBVIEW_BUILD_DIR;
}

}  // namespace swarmanoid::webview
