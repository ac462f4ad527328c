#include "web_server.hpp"

#include <utility>  // before Boost.Asio 1.74, which uses std::exchange without it

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <thread>

#include "dog_watch.hpp"
#include "klopfdog/bridge/channels.hpp"
#include "pages.hpp"
#include "participant_session.hpp"
#include "tar_writer.hpp"

namespace klopfdog::web {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;
using Request = http::request<http::string_body>;
using Response = http::response<http::string_body>;

namespace {

std::string percent_decoded(std::string_view text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '+') {
      out += ' ';
    } else if (text[i] == '%' && i + 2 < text.size() &&
               std::isxdigit(static_cast<unsigned char>(text[i + 1])) &&
               std::isxdigit(static_cast<unsigned char>(text[i + 2]))) {
      out += static_cast<char>(std::stoi(std::string(text.substr(i + 1, 2)), nullptr, 16));
      i += 2;
    } else {
      out += text[i];
    }
  }
  return out;
}

}  // namespace

// A request's target, split (outside the unnamed namespace: the server's members take it).
struct Target {
  std::string path;
  std::map<std::string, std::string> query;
  std::string get(const std::string& key) const {
    const auto it = query.find(key);
    return it == query.end() ? std::string() : it->second;
  }
};

Target parse_target(std::string_view target) {
  Target t;
  const auto mark = target.find('?');
  t.path = std::string(target.substr(0, mark));
  if (mark == std::string_view::npos) return t;
  std::string_view rest = target.substr(mark + 1);
  while (!rest.empty()) {
    const auto amp = rest.find('&');
    const auto pair = rest.substr(0, amp);
    const auto eq = pair.find('=');
    if (eq != std::string_view::npos)
      t.query[percent_decoded(pair.substr(0, eq))] = percent_decoded(pair.substr(eq + 1));
    if (amp == std::string_view::npos) break;
    rest = rest.substr(amp + 1);
  }
  return t;
}

namespace {

constexpr std::size_t kRequestLimit = 8 * 1024;
constexpr std::size_t kMessageLimit = 512;       // a participant's message, bytes
constexpr std::size_t kSocketMessageMax = 4096;  // larger ones close the socket (1009)
constexpr double kMessagesPerSecond = 40.0;      // a participant's sustained rate
constexpr long kDropsBeforeClosing = 200;        // a client that sends only garbage is let go
constexpr std::size_t kQueuedFramesLimit = 6;    // a slow client skips pictures

Response reply(const Request& req, http::status status, std::string_view type, std::string body) {
  Response res{status, req.version()};
  res.set(http::field::server, "klopfdog-web");
  res.set(http::field::content_type, std::string(type));
  res.set(http::field::cache_control, "no-store");
  res.set(http::field::x_frame_options, "DENY");
  res.set("X-Content-Type-Options", "nosniff");
  res.set("Referrer-Policy", "no-referrer");  // the token is in the URL: it must not leak on
  res.set(
      "Content-Security-Policy",
      "default-src 'self'; img-src 'self' blob:; connect-src 'self'; style-src 'self'; script-src 'self'");
  res.keep_alive(false);
  res.body() = std::move(body);
  res.prepare_payload();
  return res;
}

Response text_page(const Request& req, http::status status, const std::string& title,
                   const std::string& text) {
  return reply(req, status, "text/html; charset=utf-8",
               "<!doctype html><html lang=\"en\"><head><meta charset=\"utf-8\"><title>klopfdog: " + title +
                   "</title></head><body><h1>" + title + "</h1><p>" + text + "</p></body></html>\n");
}

Response json_reply(const Request& req, const nlohmann::json& body, http::status status = http::status::ok) {
  return reply(req, status, "application/json", body.dump() + "\n");
}

// Whether the socket's Origin is the page's own: the Host it was asked of.
bool same_origin(const Request& req) {
  const auto origin = std::string(req[http::field::origin]);
  const auto host = std::string(req[http::field::host]);
  return !host.empty() && (origin == "http://" + host || origin == "https://" + host);
}

}  // namespace

class Socket;

// A participant's session as the server holds it: the dog, and who watches it.
struct LiveSession {
  std::unique_ptr<ParticipantSession> session;
  std::weak_ptr<Socket> participant;
  std::vector<std::weak_ptr<Socket>> watchers;
  std::string dog;
};

// A dog on the LCM channels and the pages watching it; heard while anyone watches.
struct DogWatching {
  std::unique_ptr<DogWatch> watch;
  std::vector<std::weak_ptr<Socket>> watchers;
};

struct WebServer::State : std::enable_shared_from_this<WebServer::State> {
  State(const ServerOptions& o, InviteBook& i) : options(o), invites(i), acceptor(io) {}

  void accept();
  void handle(Request&& req, tcp::socket&& socket);
  Response page(const Request& req, const Target& t);
  Response api(const Request& req, const Target& t);
  void open_socket(Request&& req, tcp::socket&& socket, const Target& t);
  void start_session(const Invite& invite);
  void deliver(const std::string& invite, const std::shared_ptr<const LiveFrame>& frame);
  void watch_dog(Request&& req, tcp::socket&& socket, const std::string& dog);
  void deliver_dog(const std::string& dog, const std::shared_ptr<const LiveFrame>& frame);
  int running_sessions() const;
  nlohmann::json sessions_json() const;
  void end_session(const std::string& invite, const std::string& state);
  void report(Request req, std::shared_ptr<beast::tcp_stream> stream);

  ServerOptions options;
  InviteBook& invites;
  net::io_context io;
  tcp::acceptor acceptor;
  std::map<std::string, LiveSession> sessions;  // by invite token
  std::map<std::string, DogWatching> dogs;      // by dog name
  long dropped_messages = 0;
};

// One WebSocket: a participant's (commands in, pictures out) or a watcher's (out only).
class Socket : public std::enable_shared_from_this<Socket> {
 public:
  Socket(tcp::socket&& socket, std::shared_ptr<WebServer::State> server, std::string invite, bool participant)
      : ws_(std::move(socket)),
        server_(std::move(server)),
        invite_(std::move(invite)),
        participant_(participant) {}

  void accept(Request req) {
    ws_.read_message_max(kSocketMessageMax);
    ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    ws_.async_accept(req, [self = shared_from_this()](beast::error_code ec) {
      if (!ec) self->read();
    });
  }
  void send_text(std::string text) { queue({std::move(text), false}); }
  void send_frame(const std::shared_ptr<const LiveFrame>& frame) {
    if (outbox_.size() > kQueuedFramesLimit) return;
    send_text(frame->state_json);
    for (const auto* image : {&frame->camera_jpeg, &frame->outside_jpeg}) {
      if (image->empty()) continue;
      std::string bytes(1, image == &frame->camera_jpeg ? '\1' : '\2');
      bytes.append(reinterpret_cast<const char*>(image->data()), image->size());
      queue({std::move(bytes), true});
    }
  }
  void close() {
    ws_.async_close(websocket::close_code::going_away, [self = shared_from_this()](beast::error_code) {});
  }
  long dropped() const { return dropped_; }

 private:
  struct Outgoing {
    std::string bytes;
    bool binary;
  };
  void queue(Outgoing out) {
    outbox_.push_back(std::move(out));
    if (outbox_.size() == 1) write();
  }
  void write() {
    ws_.binary(outbox_.front().binary);
    ws_.async_write(net::buffer(outbox_.front().bytes),
                    [self = shared_from_this()](beast::error_code ec, std::size_t) {
                      if (ec) return;
                      self->outbox_.pop_front();
                      if (!self->outbox_.empty()) self->write();
                    });
  }
  void read() {
    ws_.async_read(in_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (ec) return self->gone();
      self->on_message();
      self->in_.consume(self->in_.size());
      if (self->dropped_ > kDropsBeforeClosing) return self->close();
      self->read();
    });
  }
  void on_message();
  std::optional<Command> parse(const std::string& text) const;
  void drop() {
    ++dropped_;
    ++server_->dropped_messages;
  }
  void gone();

  websocket::stream<beast::tcp_stream> ws_;
  std::shared_ptr<WebServer::State> server_;
  std::string invite_;
  bool participant_;
  beast::flat_buffer in_;
  std::deque<Outgoing> outbox_;
  long dropped_ = 0;
  double allowance_ = kMessagesPerSecond;
  std::chrono::steady_clock::time_point last_{std::chrono::steady_clock::now()};
};

// Checks a participant's message for size, rate, JSON shape and values: anything
// else is counted and dropped, and the session goes on.
void Socket::on_message() {
  const auto now = std::chrono::steady_clock::now();
  allowance_ = std::min(kMessagesPerSecond,
                        allowance_ + kMessagesPerSecond * std::chrono::duration<double>(now - last_).count());
  last_ = now;
  if (!participant_ || !ws_.got_text() || in_.size() > kMessageLimit || allowance_ < 1.0) return drop();
  allowance_ -= 1.0;
  const auto command = parse(beast::buffers_to_string(in_.data()));
  const auto it = server_->sessions.find(invite_);
  if (!command || it == server_->sessions.end() || !it->second.session->post(*command)) return drop();
}

std::optional<Command> Socket::parse(const std::string& text) const {
  const auto json = nlohmann::json::parse(text, nullptr, false);
  if (!json.is_object() || !json.contains("t") || !json["t"].is_string()) return std::nullopt;
  const auto kind = json["t"].get<std::string>();
  Command c;
  using K = Command::Kind;
  static const std::map<std::string, K> kinds{
      {"press", K::kPress},    {"release", K::kRelease}, {"chest", K::kChest},
      {"ball", K::kBall},      {"consent", K::kConsent}, {"begin", K::kBegin},
      {"give_up", K::kGiveUp}, {"task", K::kTask},       {"release_all", K::kReleaseAll}};
  const auto found = kinds.find(kind);
  if (found == kinds.end()) return std::nullopt;
  c.kind = found->second;
  if (c.kind == K::kPress || c.kind == K::kRelease) {
    if (!json.contains("s") || !json["s"].is_string() ||
        !hal::parse_touch_sensor(json["s"].get<std::string>(), &c.touch))
      return std::nullopt;
  }
  if (c.kind == K::kChest || c.kind == K::kBall) {
    if (!json.contains("on") || !json["on"].is_boolean()) return std::nullopt;
    c.on = json["on"].get<bool>();
  }
  if (c.kind == K::kBall && c.on) {
    if (!json.contains("ahead") || !json.contains("left") || !json["ahead"].is_number() ||
        !json["left"].is_number())
      return std::nullopt;
    c.ahead_m = json["ahead"].get<double>();
    c.left_m = json["left"].get<double>();
    if (!(c.ahead_m >= 0.15 && c.ahead_m <= 0.8 && c.left_m >= -0.3 && c.left_m <= 0.3)) return std::nullopt;
  }
  return c;
}

void Socket::gone() {
  if (!participant_) return;
  const auto it = server_->sessions.find(invite_);
  if (it == server_->sessions.end() || it->second.participant.lock().get() != this) return;
  it->second.session->connected(false);
}

// One HTTP request on a connection, then it closes (the pages are few and small).
class HttpConnection : public std::enable_shared_from_this<HttpConnection> {
 public:
  HttpConnection(tcp::socket&& socket, std::shared_ptr<WebServer::State> server)
      : stream_(std::move(socket)), server_(std::move(server)) {}
  void start() {
    parser_.header_limit(kRequestLimit);
    parser_.body_limit(kRequestLimit);
    stream_.expires_after(std::chrono::seconds(15));
    http::async_read(stream_, buffer_, parser_,
                     [self = shared_from_this()](beast::error_code ec, std::size_t) {
                       if (ec) {
                         if (ec != http::error::end_of_stream) self->refuse(ec);
                         return;
                       }
                       self->stream_.expires_never();
                       self->server_->handle(self->parser_.release(), self->stream_.release_socket());
                     });
  }

 private:
  void refuse(beast::error_code) {
    auto res = std::make_shared<Response>(http::status::bad_request, 11);
    res->set(http::field::content_type, "text/plain");
    res->body() = "bad request\n";
    res->keep_alive(false);
    res->prepare_payload();
    http::async_write(stream_, *res, [self = shared_from_this(), res](beast::error_code, std::size_t) {
      beast::error_code ignored;
      self->stream_.socket().shutdown(tcp::socket::shutdown_both, ignored);
    });
  }
  beast::tcp_stream stream_;
  beast::flat_buffer buffer_;
  http::request_parser<http::string_body> parser_;
  std::shared_ptr<WebServer::State> server_;
};

void send_response(tcp::socket&& socket, Response&& response) {
  auto stream = std::make_shared<beast::tcp_stream>(std::move(socket));
  auto res = std::make_shared<Response>(std::move(response));
  http::async_write(*stream, *res, [stream, res](beast::error_code, std::size_t) {
    beast::error_code ignored;
    stream->socket().shutdown(tcp::socket::shutdown_both, ignored);
  });
}

void WebServer::State::accept() {
  acceptor.async_accept([self = shared_from_this()](beast::error_code ec, tcp::socket socket) {
    if (!self->acceptor.is_open()) return;
    if (!ec) std::make_shared<HttpConnection>(std::move(socket), self)->start();
    self->accept();
  });
}

void WebServer::State::handle(Request&& req, tcp::socket&& socket) {
  const auto target = parse_target(std::string_view(req.target().data(), req.target().size()));
  if (websocket::is_upgrade(req)) return open_socket(std::move(req), std::move(socket), target);
  if (target.path == "/api/report" && invites.is_experimenter(target.get("k")))
    return report(std::move(req), std::make_shared<beast::tcp_stream>(std::move(socket)));
  send_response(std::move(socket), target.path.rfind("/api/", 0) == 0 ? api(req, target) : page(req, target));
}

Response WebServer::State::page(const Request& req, const Target& t) {
  if (req.method() != http::verb::get)
    return text_page(req, http::status::method_not_allowed, "Not allowed", "GET only.");
  const auto serve = [&](std::string_view name) {
    const auto* file = find_page(name);
    if (!file) return text_page(req, http::status::not_found, "Not found", "There is no such page.");
    const auto type = content_type(name);
    const bool html = type.substr(0, 9) == "text/html";
    return reply(req, http::status::ok, type,
                 html ? with_token(file->body, t.get("k")) : std::string(file->body));
  };
  if (t.path == "/") return serve("index.html");
  const auto token = t.get("k");
  const Invite* invite = invites.find(token);
  const bool experimenter = invites.is_experimenter(token);
  const auto refused = [&] {
    return text_page(req, http::status::forbidden, "Not your link",
                     "This link is not valid (or no longer). Please ask the experimenter for a link.");
  };
  if (t.path.rfind("/static/", 0) == 0) {
    const auto name = t.path.substr(8);
    if (!(experimenter || (invite && invite->state != "revoked")) || name.find('/') != std::string::npos)
      return refused();
    return serve(name);
  }
  if (t.path == "/experimenter" || t.path == "/watch")
    return experimenter ? serve(t.path.substr(1) + ".html") : refused();
  if (t.path != "/participant")
    return text_page(req, http::status::not_found, "Not found", "There is no such page.");
  if (!invite || invite->state == "revoked") return refused();
  const auto live = sessions.find(invite->token);
  if (invite->state == "finished" || invite->state == "ended" ||
      (live != sessions.end() && live->second.session->status().finished))
    return text_page(req, http::status::gone, "This session is over", "Thank you for taking part.");
  if (!sessions.count(invite->token) && invite->state == "invited" &&
      running_sessions() >= options.max_sessions)
    return text_page(
        req, http::status::service_unavailable, "Full right now",
        "Every place in the study is taken at the moment. Please try your link again in a few minutes.");
  return serve("participant.html");
}

void WebServer::State::open_socket(Request&& req, tcp::socket&& socket, const Target& t) {
  const auto token = t.get("k");
  const bool participant = t.path == "/ws/participant";
  const bool watch = t.path == "/ws/watch";
  if (watch && !t.get("dog").empty() && same_origin(req) && invites.is_experimenter(token))
    return watch_dog(std::move(req), std::move(socket), t.get("dog"));
  const Invite* invite = participant ? invites.find(token) : invites.find(t.get("session"));
  const bool allowed = same_origin(req) && invite && invite->state != "revoked" &&
                       (participant || (watch && invites.is_experimenter(token)));
  if (!allowed)
    return send_response(std::move(socket), text_page(req, http::status::forbidden, "Refused", "No."));
  auto it = sessions.find(invite->token);
  if (participant && it == sessions.end()) {
    if (invite->state != "invited" || running_sessions() >= options.max_sessions)
      return send_response(std::move(socket), text_page(req, http::status::service_unavailable, "Refused",
                                                        "This session is over, or the study is full."));
    try {
      start_session(*invite);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "klopfdog web: cannot start a session: %s\n", e.what());
      return send_response(std::move(socket), text_page(req, http::status::internal_server_error, "Sorry",
                                                        "The dog could not start."));
    }
    it = sessions.find(invite->token);
  }
  if (it == sessions.end() || (participant && it->second.session->status().finished))
    return send_response(std::move(socket),
                         text_page(req, http::status::gone, "Over", "This session is over."));
  auto ws = std::make_shared<Socket>(std::move(socket), shared_from_this(), invite->token, participant);
  if (participant) {
    if (auto old = it->second.participant.lock()) old->close();  // a rejoin replaces the old socket
    it->second.participant = ws;
    it->second.session->connected(true);
  } else {
    it->second.watchers.push_back(ws);
  }
  ws->accept(std::move(req));
}

void WebServer::State::start_session(const Invite& invite) {
  SessionSetup setup{invite.token,
                     invite.participant,
                     options.dog_prefix + std::to_string(invite.participant + 1),
                     invites.log_path(invite),
                     options.lcm_url,
                     options.study_sets_path};
  std::weak_ptr<State> weak = shared_from_this();
  const std::string token = invite.token;
  auto session =
      std::make_unique<ParticipantSession>(setup, [weak, token](std::shared_ptr<const LiveFrame> f) {
        if (auto self = weak.lock()) net::post(self->io, [self, token, f] { self->deliver(token, f); });
      });
  auto& live = sessions[token];
  live.session = std::move(session);
  live.dog = setup.dog;
  invites.set_state(token, "running");
}

void WebServer::State::deliver(const std::string& invite, const std::shared_ptr<const LiveFrame>& frame) {
  const auto it = sessions.find(invite);
  if (it == sessions.end()) return;
  auto& live = it->second;
  if (auto p = live.participant.lock()) p->send_frame(frame);
  std::erase_if(live.watchers, [](const std::weak_ptr<Socket>& w) { return w.expired(); });
  for (auto& w : live.watchers)
    if (auto s = w.lock()) s->send_frame(frame);
  const auto status = live.session->status();
  if (status.finished && invites.find(invite)->state == "running")
    invites.set_state(invite, status.step == "done" ? "finished" : "ended");
}

// A watcher of a dog on the channels: the first one starts hearing it.
void WebServer::State::watch_dog(Request&& req, tcp::socket&& socket, const std::string& dog) {
  if (options.lcm_url.empty() || !bridge::valid_dog_name(dog))
    return send_response(std::move(socket), text_page(req, http::status::bad_request, "Refused",
                                                      "No such dog name, or this server hears no LCM."));
  auto& watching = dogs[dog];
  if (!watching.watch) {
    std::weak_ptr<State> weak = shared_from_this();
    try {
      watching.watch =
          std::make_unique<DogWatch>(options.lcm_url, dog, [weak, dog](std::shared_ptr<const LiveFrame> f) {
            if (auto self = weak.lock()) net::post(self->io, [self, dog, f] { self->deliver_dog(dog, f); });
          });
    } catch (const std::exception& e) {
      dogs.erase(dog);
      return send_response(std::move(socket), text_page(req, http::status::internal_server_error, "Sorry",
                                                        "LCM could not start."));
    }
  }
  auto ws = std::make_shared<Socket>(std::move(socket), shared_from_this(), "", false);
  watching.watchers.push_back(ws);
  ws->accept(std::move(req));
}

// Sends a watched dog's picture on, and stops hearing a dog nobody watches any more.
void WebServer::State::deliver_dog(const std::string& dog, const std::shared_ptr<const LiveFrame>& frame) {
  const auto it = dogs.find(dog);
  if (it == dogs.end()) return;
  std::erase_if(it->second.watchers, [](const std::weak_ptr<Socket>& w) { return w.expired(); });
  if (it->second.watchers.empty()) {
    dogs.erase(it);
    return;
  }
  for (auto& w : it->second.watchers)
    if (auto s = w.lock()) s->send_frame(frame);
}

int WebServer::State::running_sessions() const {
  int n = 0;
  for (const auto& [token, live] : sessions)
    if (!live.session->status().finished) ++n;
  return n;
}

nlohmann::json WebServer::State::sessions_json() const {
  auto list = nlohmann::json::array();
  for (const auto& invite : invites.all()) {
    nlohmann::json row{{"invite", invite.token},
                       {"label", invite.label},
                       {"participant", invite.participant},
                       {"state", invite.state},
                       {"step", ""},
                       {"time_s", 0.0},
                       {"dog", ""},
                       {"connected", false}};
    if (const auto it = sessions.find(invite.token); it != sessions.end()) {
      const auto status = it->second.session->status();
      row["step"] = status.step;
      row["time_s"] = status.time_s;
      row["dog"] = it->second.dog;
      row["connected"] = !it->second.participant.expired();
      if (!status.error.empty()) row["error"] = status.error;
    }
    list.push_back(row);
  }
  return {{"sessions", list}, {"dropped_messages", dropped_messages}};
}

// Ends the session (its log closed) and records the invite's new state; a session that
// had reached its end stays "finished" unless it is revoked.
void WebServer::State::end_session(const std::string& invite, const std::string& state) {
  const auto it = sessions.find(invite);
  bool done = false;
  if (it != sessions.end()) {
    if (auto p = it->second.participant.lock()) p->close();
    it->second.session->end();
    done = it->second.session->status().step == "done";
  }
  invites.set_state(invite, done && state != "revoked" ? "finished" : state);
}

Response WebServer::State::api(const Request& req, const Target& t) {
  if (!invites.is_experimenter(t.get("k")))
    return json_reply(req, {{"error", "not the experimenter's token"}}, http::status::forbidden);
  const bool post = req.method() == http::verb::post;
  const auto invite_token = t.get("invite");
  const Invite* invite = invites.find(invite_token);
  if (t.path == "/api/sessions") return json_reply(req, sessions_json());
  if (t.path == "/api/invite" && post) {
    const auto& made = invites.make(t.get("label").substr(0, 80));
    const auto host = std::string(req[http::field::host]);
    return json_reply(req,
                      {{"invite", made.token}, {"link", "http://" + host + "/participant?k=" + made.token}});
  }
  if (t.path == "/api/logs") {
    std::vector<std::pair<std::string, std::string>> files;
    for (const auto& i : invites.all())
      if (std::filesystem::exists(invites.log_path(i)))
        files.emplace_back(i.token + ".lcmlog", invites.log_path(i));
    return reply(req, http::status::ok, "application/x-tar", tar_of(files));
  }
  if (!invite) return json_reply(req, {{"error", "no such invite"}}, http::status::not_found);
  if (t.path == "/api/export") {
    std::ifstream in(invites.log_path(*invite), std::ios::binary);
    if (!in)
      return json_reply(req, {{"error", "that participant has no finished log"}}, http::status::not_found);
    std::stringstream bytes;
    bytes << in.rdbuf();
    auto res = reply(req, http::status::ok, "application/octet-stream", bytes.str());
    res.set(http::field::content_disposition, "attachment; filename=\"" + invite->token + ".lcmlog\"");
    return res;
  }
  if (!post) return json_reply(req, {{"error", "POST only"}}, http::status::method_not_allowed);
  const std::string token = invite->token;
  if (t.path == "/api/revoke")
    end_session(token, "revoked");
  else if (t.path == "/api/end")
    end_session(token, "ended");
  else if (t.path == "/api/delete") {
    end_session(token, "ended");
    sessions.erase(token);
    invites.erase(token);
  } else {
    return json_reply(req, {{"error", "no such call"}}, http::status::not_found);
  }
  return json_reply(req, {{"ok", true}});
}

// study-report over every finished log, on a thread of its own (it takes seconds).
void WebServer::State::report(Request req, std::shared_ptr<beast::tcp_stream> stream) {
  std::string command = "'" + options.study_report_binary + "' --out '" + invites.dir() + "/report'";
  int logs = 0;
  for (const auto& i : invites.all())
    if (std::filesystem::exists(invites.log_path(i))) command += " '" + invites.log_path(i) + "'", ++logs;
  std::thread([self = shared_from_this(), req = std::move(req), stream, command, logs] {
    std::string said;
    int status = -1;
    if (logs > 0) {
      if (FILE* pipe = ::popen((command + " 2>&1").c_str(), "r")) {
        char line[512];
        while (std::fgets(line, sizeof line, pipe)) said += line;
        status = ::pclose(pipe);
      }
    }
    std::ifstream in(self->invites.dir() + "/report/report.md");
    std::stringstream text;
    text << in.rdbuf();
    auto res = std::make_shared<Response>(
        status == 0 ? reply(req, http::status::ok, "text/markdown; charset=utf-8", text.str())
                    : reply(req, http::status::conflict, "text/plain; charset=utf-8",
                            logs == 0 ? "no finished session yet\n" : "study-report failed:\n" + said));
    net::post(self->io, [stream, res] {
      http::async_write(*stream, *res, [stream, res](beast::error_code, std::size_t) {
        beast::error_code ignored;
        stream->socket().shutdown(tcp::socket::shutdown_both, ignored);
      });
    });
  }).detach();
}

WebServer::WebServer(const ServerOptions& options, InviteBook& invites)
    : state_(std::make_shared<State>(options, invites)) {
  beast::error_code ec;
  const auto address = net::ip::make_address(options.bind, ec);
  if (ec) throw std::runtime_error("--bind " + options.bind + ": not an IP address");
  const tcp::endpoint endpoint{address, options.port};
  auto& acceptor = state_->acceptor;
  acceptor.open(endpoint.protocol(), ec);
  if (!ec) acceptor.set_option(net::socket_base::reuse_address(true), ec);
  if (!ec) acceptor.bind(endpoint, ec);
  if (!ec) acceptor.listen(net::socket_base::max_listen_connections, ec);
  if (ec)
    throw std::runtime_error("cannot listen on " + options.bind + ":" + std::to_string(options.port) + ": " +
                             ec.message());
}

WebServer::~WebServer() { stop(); }

std::uint16_t WebServer::port() const { return state_->acceptor.local_endpoint().port(); }

void WebServer::run() {
  net::signal_set signals(state_->io, SIGINT, SIGTERM);
  signals.async_wait([this](beast::error_code ec, int) {
    if (!ec) stop();
  });
  state_->accept();
  state_->io.run();
}

void WebServer::stop() {
  net::post(state_->io, [state = state_] {
    beast::error_code ignored;
    state->acceptor.close(ignored);
    for (auto& [token, live] : state->sessions) {
      live.session->end();
      const auto status = live.session->status();
      if (state->invites.find(token) && state->invites.find(token)->state == "running")
        state->invites.set_state(token, status.step == "done" ? "finished" : "ended");
    }
    state->io.stop();
  });
}

}  // namespace klopfdog::web
