#include "tools/view/view_server.h"

#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include <algorithm>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace helmsman::view {

namespace {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace asio = boost::asio;
using tcp = asio::ip::tcp;

struct StaticFile {
  std::string body;
  std::string mime;
};

std::string mime_of(const std::string& name) {
  auto ends = [&](const std::string& ext) {
    return name.size() >= ext.size() && name.compare(name.size() - ext.size(), ext.size(), ext) == 0;
  };
  if (ends(".html")) return "text/html; charset=utf-8";
  if (ends(".js")) return "text/javascript; charset=utf-8";
  if (ends(".css")) return "text/css; charset=utf-8";
  if (ends(".png")) return "image/png";
  if (ends(".svg")) return "image/svg+xml";
  if (ends(".json")) return "application/json";
  return "text/plain; charset=utf-8";
}

bool safe_name(const std::string& name) {
  if (name.empty() || name[0] == '.') return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '_' ||
           c == '-';
  });
}

std::map<std::string, StaticFile> load_web_dir(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw std::runtime_error("--web-dir: '" + dir + "' is not a folder");
  std::map<std::string, StaticFile> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_regular_file() || !safe_name(name)) continue;
    std::ifstream in(entry.path(), std::ios::binary);
    std::ostringstream body;
    body << in.rdbuf();
    files[name] = {body.str(), mime_of(name)};
  }
  if (!files.count("index.html")) throw std::runtime_error("--web-dir: '" + dir + "' has no index.html");
  return files;
}

}  // namespace

class WsSession;

struct ViewServer::Impl : std::enable_shared_from_this<ViewServer::Impl> {
  asio::io_context& io;
  tcp::acceptor acceptor;
  std::map<std::string, StaticFile> files;
  CommandHandler on_command;
  std::string scenario_json = "{}";
  std::string state_json = "{}";
  std::vector<std::weak_ptr<WsSession>> sessions;

  Impl(asio::io_context& io_, CommandHandler handler) : io(io_), acceptor(io_), on_command(std::move(handler)) {}
  void accept();
  template <typename F>
  void for_each_session(F f);
};

// One page's WebSocket: a reply queue and the newest scenario / state not yet
// written; one write at a time.
class WsSession : public std::enable_shared_from_this<WsSession> {
 public:
  WsSession(tcp::socket&& socket, std::shared_ptr<ViewServer::Impl> server)
      : ws_(std::move(socket)), server_(std::move(server)) {}

  void start(http::request<http::string_body> req) {
    ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    ws_.async_accept(req, [self = shared_from_this()](beast::error_code ec) {
      if (ec) return;
      self->open_ = true;
      self->send_scenario(self->server_->scenario_json);
      self->send_state(self->server_->state_json);
      self->read();
    });
  }
  void send_scenario(const std::string& json) {
    pending_scenario_ = json;
    write_next();
  }
  void send_state(const std::string& json) {
    pending_state_ = json;
    write_next();
  }

 private:
  void read() {
    ws_.async_read(in_, [self = shared_from_this()](beast::error_code ec, size_t) {
      if (ec) {
        self->open_ = false;
        return;
      }
      const std::string text = beast::buffers_to_string(self->in_.data());
      self->in_.consume(self->in_.size());
      self->replies_.push_back(self->server_->on_command(text));
      self->write_next();
      self->read();
    });
  }
  void write_next() {
    if (!open_ || writing_) return;
    if (!replies_.empty()) {
      out_ = std::move(replies_.front());
      replies_.pop_front();
    } else if (!pending_scenario_.empty()) {
      out_.swap(pending_scenario_);
      pending_scenario_.clear();
    } else if (!pending_state_.empty()) {
      out_.swap(pending_state_);
      pending_state_.clear();
    } else {
      return;
    }
    writing_ = true;
    ws_.text(true);
    ws_.async_write(asio::buffer(out_), [self = shared_from_this()](beast::error_code ec, size_t) {
      self->writing_ = false;
      if (ec) {
        self->open_ = false;
        return;
      }
      self->write_next();
    });
  }

  websocket::stream<beast::tcp_stream> ws_;
  std::shared_ptr<ViewServer::Impl> server_;
  beast::flat_buffer in_;
  std::deque<std::string> replies_;
  std::string pending_scenario_, pending_state_, out_;
  bool open_ = false;
  bool writing_ = false;
};

// One HTTP connection: requests until close, or the upgrade to a WebSocket.
class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(tcp::socket&& socket, std::shared_ptr<ViewServer::Impl> server)
      : stream_(std::move(socket)), server_(std::move(server)) {}

  void read() {
    req_ = {};
    stream_.expires_after(std::chrono::seconds(60));
    http::async_read(stream_, buffer_, req_, [self = shared_from_this()](beast::error_code ec, size_t) {
      if (ec) return;  // closed, timed out or malformed: drop the connection
      self->handle();
    });
  }

 private:
  void handle() {
    std::string target(req_.target());
    const size_t q = target.find('?');
    if (q != std::string::npos) target.resize(q);
    if (websocket::is_upgrade(req_)) {
      if (target != "/ws") return reply(http::status::not_found, "only /ws is a WebSocket\n", "text/plain");
      // Browsers send the page's origin: a page of another site open in the
      // same browser must not steer the simulation through this socket.
      const std::string origin(req_[http::field::origin]), host(req_[http::field::host]);
      if (!origin.empty() && origin != "http://" + host)
        return reply(http::status::forbidden, "WebSocket only for the view's own page\n", "text/plain");
      stream_.expires_never();
      auto ws = std::make_shared<WsSession>(stream_.release_socket(), server_);
      server_->sessions.push_back(ws);
      ws->start(std::move(req_));
      return;
    }
    if (req_.method() != http::verb::get && req_.method() != http::verb::head)
      return reply(http::status::method_not_allowed, "GET only\n", "text/plain");
    if (target == "/state.json") return reply(http::status::ok, server_->state_json, "application/json");
    if (target == "/scenario.json") return reply(http::status::ok, server_->scenario_json, "application/json");
    const std::string name = target == "/" ? "index.html" : target.substr(1);
    const auto it = target.empty() || target[0] != '/' ? server_->files.end() : server_->files.find(name);
    if (it == server_->files.end()) return reply(http::status::not_found, "not found\n", "text/plain");
    reply(http::status::ok, it->second.body, it->second.mime);
  }

  void reply(http::status status, const std::string& body, const std::string& mime) {
    auto res = std::make_shared<http::response<http::string_body>>(status, req_.version());
    res->set(http::field::server, "helmsman_view");
    res->set(http::field::content_type, mime);
    res->set(http::field::cache_control, "no-store");
    res->keep_alive(req_.keep_alive());
    if (req_.method() != http::verb::head) res->body() = body;
    res->prepare_payload();
    if (req_.method() == http::verb::head) res->content_length(body.size());
    http::async_write(stream_, *res, [self = shared_from_this(), res](beast::error_code ec, size_t) {
      if (ec || !res->keep_alive()) {
        beast::error_code ignored;
        self->stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
        return;
      }
      self->read();
    });
  }

  beast::tcp_stream stream_;
  std::shared_ptr<ViewServer::Impl> server_;
  beast::flat_buffer buffer_;
  http::request<http::string_body> req_;
};

void ViewServer::Impl::accept() {
  acceptor.async_accept([self = shared_from_this()](beast::error_code ec, tcp::socket socket) {
    if (!self->acceptor.is_open()) return;
    if (!ec) std::make_shared<HttpSession>(std::move(socket), self)->read();
    self->accept();
  });
}

template <typename F>
void ViewServer::Impl::for_each_session(F f) {
  sessions.erase(std::remove_if(sessions.begin(), sessions.end(), [](const auto& w) { return w.expired(); }),
                 sessions.end());
  for (auto& w : sessions)
    if (auto s = w.lock()) f(*s);
}

ViewServer::ViewServer(asio::io_context& io, const ServerOptions& options, CommandHandler on_command)
    : impl_(std::make_shared<Impl>(io, std::move(on_command))) {
  impl_->files = load_web_dir(options.web_dir);
  beast::error_code ec;
  const auto address = asio::ip::make_address(options.bind_address, ec);
  if (ec) throw std::runtime_error("--bind: '" + options.bind_address + "' is not an IP address");
  const tcp::endpoint endpoint(address, static_cast<unsigned short>(options.port));
  const std::string where = options.bind_address + ":" + std::to_string(options.port);
  impl_->acceptor.open(endpoint.protocol(), ec);
  if (!ec) impl_->acceptor.set_option(asio::socket_base::reuse_address(true), ec);
  if (!ec) impl_->acceptor.bind(endpoint, ec);
  if (!ec) impl_->acceptor.listen(asio::socket_base::max_listen_connections, ec);
  if (ec) throw std::runtime_error("cannot listen on " + where + ": " + ec.message());
  impl_->accept();
}

ViewServer::~ViewServer() {
  beast::error_code ignored;
  impl_->acceptor.close(ignored);
}

int ViewServer::port() const { return impl_->acceptor.local_endpoint().port(); }
int ViewServer::num_files() const { return static_cast<int>(impl_->files.size()); }

void ViewServer::set_scenario(const std::string& json) {
  impl_->scenario_json = json;
  impl_->for_each_session([&](WsSession& s) { s.send_scenario(json); });
}

void ViewServer::set_state(const std::string& json) {
  impl_->state_json = json;
  impl_->for_each_session([&](WsSession& s) { s.send_state(json); });
}

}  // namespace helmsman::view
