// helmsman_view's HTTP and WebSocket server (Boost.Beast, one thread, the
// caller's io_context). It serves only the files found in the web folder at
// start (by exact name: no paths, so nothing outside it can be reached), the
// page's current data as JSON, and one WebSocket for live updates and
// controls:
//
//   GET /                 index.html of the web folder
//   GET /<name>           a file of the web folder (names [A-Za-z0-9._-], no leading dot)
//   GET /state.json       the last state message sent to the page
//   GET /scenario.json    the scenario message
//   GET /ws               WebSocket: the server sends the scenario message on
//                         connect and whenever it changes, and state messages
//                         (coalesced: a slow page gets the newest); the page
//                         sends controls, each answered by {"type":"ack",...};
//                         an upgrade whose Origin is not this server is refused (403)
#pragma once

#include <boost/asio/io_context.hpp>

#include <functional>
#include <memory>
#include <string>

namespace helmsman::view {

struct ServerOptions {
  // address to listen on; 127.0.0.1 keeps the view (and its controls) on this machine
  std::string bind_address = "127.0.0.1";
  // TCP port [0 = any free one, see ViewServer::port()]
  int port = 8080;
  // folder of the static files (index.html, view.js, view.css, ...)
  std::string web_dir;
};

class ViewServer {
 public:
  // `on_command` gets each text message of a page and returns the JSON reply.
  using CommandHandler = std::function<std::string(const std::string&)>;

  // Listens at once; throws std::runtime_error naming the address or the web
  // folder when it cannot.
  ViewServer(boost::asio::io_context& io, const ServerOptions& options, CommandHandler on_command);
  ~ViewServer();
  ViewServer(const ViewServer&) = delete;
  ViewServer& operator=(const ViewServer&) = delete;

  int port() const;
  int num_files() const;
  // Sends to every page and keeps it for new pages and GET /scenario.json.
  void set_scenario(const std::string& json);
  // Sends to every page and keeps it for GET /state.json.
  void set_state(const std::string& json);

  struct Impl;  // the sessions and files (view_server.cpp)

 private:
  std::shared_ptr<Impl> impl_;
};

}  // namespace helmsman::view
