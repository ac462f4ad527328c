// The web study's HTTP and WebSocket server (Boost.Beast, one network thread): the
// pages built into the program, the experimenter's API, and a socket per participant
// to their session. Every request and socket is checked against a token; a socket's
// Origin must be the page's own; every inbound message is checked for size, type and
// rate, and a bad one is counted and dropped.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "invite_book.hpp"

namespace klopfdog::web {

struct ServerOptions {
  std::string bind = "127.0.0.1";
  std::uint16_t port = 8080;  // 0: a free port
  int max_sessions = 8;
  std::string dog_prefix = "web";  // session N's channels are under the dog name PREFIX<N+1>
  std::string lcm_url;             // "" : sessions are not published on LCM
  std::string study_sets_path;
  std::string study_report_binary;  // klopfdog-study-report, for /api/report
};

class WebServer {
 public:
  // Binds (throws std::runtime_error with the reason when it cannot).
  WebServer(const ServerOptions& options, InviteBook& invites);
  ~WebServer();
  WebServer(const WebServer&) = delete;
  WebServer& operator=(const WebServer&) = delete;

  std::uint16_t port() const;
  // Serves until stop() (from any thread, or a signal handler's thread).
  void run();
  // Stops serving; every running session ends its trial and closes its log.
  void stop();

  struct State;  // the network thread's: sockets, sessions, invites (web_server.cpp)

 private:
  std::shared_ptr<State> state_;
};

}  // namespace klopfdog::web
