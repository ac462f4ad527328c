#include "klopfdog/ers7_link/ers7_body.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/eventfd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <opencv2/core.hpp>
#include <stdexcept>
#include <system_error>

#include "klopfdog/robot/motion.hpp"
#include "klopfdog/robot/touch_fields.hpp"
#include "klopfdog/robot/vision.hpp"
#include "openssl_mac.hpp"
#include "pc_session.hpp"

namespace klopfdog::ers7_link {

namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;
using namespace protocol;

constexpr auto kHeartbeatEvery = 100ms;
constexpr auto kHandshakeTimeout = 1s;
constexpr auto kConnectTimeout = 500ms;
constexpr auto kFirstBackoff = 100ms;
constexpr auto kLongestBackoff = 1000ms;
constexpr auto kBallForgottenAfter = 1s;
constexpr std::size_t kInputBytes = 64 * 1024;

template <class T, std::size_t N>
class Ring {
 public:
  void push(const T& item) {
    if (count_ == N) head_ = (head_ + 1) % N, --count_;
    items_[(head_ + count_++) % N] = item;
  }
  bool pop(T& item) {
    if (count_ == 0) return false;
    item = items_[head_];
    head_ = (head_ + 1) % N;
    --count_;
    return true;
  }
  bool empty() const { return count_ == 0; }
  void clear() { head_ = count_ = 0; }

 private:
  std::array<T, N> items_{};
  std::size_t head_ = 0, count_ = 0;
};

hal::Posture posture_of(const openr::LinkSensorFrame& f) {
  if (f.walking) return hal::Posture::kWalking;
  if (!f.settled) return hal::Posture::kMoving;
  switch (f.key_pose) {
    case motion::kPoseSit: return hal::Posture::kSitting;
    case motion::kPoseLie: return hal::Posture::kLying;
    case motion::kPoseStand: return hal::Posture::kStanding;
    default: return hal::Posture::kMoving;
  }
}

// The robot's units (micro-radians, um/s^2, micrometres) into the HAL's SI units.
void convert(const openr::LinkSensorFrame& in, const hal::BallSighting& ball, hal::SensorUpdate& out) {
  const std::int64_t latest = static_cast<std::int64_t>(in.frame_number) + ers7::kFramesPerUpdate - 1;
  out.utime = latest * ers7::kFrameMs * 1000;
  out.frame_number = latest;
  out.sample_count = ers7::kFramesPerUpdate;
  for (int k = 0; k < ers7::kFramesPerUpdate; ++k) {
    const openr::LinkSample& s = in.samples[k];
    hal::SensorSample& h = out.samples[static_cast<std::size_t>(k)];
    for (int j = 0; j < ers7::kJointCount; ++j)
      h.joint_angles_rad[static_cast<std::size_t>(j)] = s.joint_urad[j] * 1e-6;
    for (int a = 0; a < 3; ++a) h.accelerometer_mps2[static_cast<std::size_t>(a)] = s.accel_um_s2[a] * 1e-6;
    for (int leg = 0; leg < ers7::kLegCount; ++leg)
      h.paw_contact[static_cast<std::size_t>(leg)] = s.paw[leg] != 0;
    hal::copy_touch_sensors(s, h);
    h.chest_distance_m = s.chest_um * 1e-6;
    h.head_near_distance_m = s.head_near_um * 1e-6;
    h.head_far_distance_m = s.head_far_um * 1e-6;
  }
  out.ball = ball;
  out.posture = posture_of(in);
  out.action = in.action;
  out.action_finished = in.action_finished;
}

std::uint64_t now_us() {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::microseconds>(Clock::now().time_since_epoch()).count());
}

}  // namespace

const char* link_state_name(LinkState state) {
  switch (state) {
    case LinkState::kConnecting: return "connecting";
    case LinkState::kUp: return "up";
    case LinkState::kDown: return "down";
  }
  return "unknown";
}

void parse_robot_address(const std::string& text, Ers7BodyConfig& config) {
  const auto colon = text.rfind(':');
  config.host = colon == std::string::npos ? text : text.substr(0, colon);
  if (colon != std::string::npos) {
    const int port = std::stoi(text.substr(colon + 1));
    if (port <= 0 || port > 65535) throw std::invalid_argument("port out of range");
    config.port = port;
  }
  if (config.host.empty()) throw std::invalid_argument("no host");
}

std::vector<std::uint8_t> load_key_file(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw std::runtime_error("cannot read the key file " + path);
  const std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  std::uint8_t key[kMaxKeyBytes];
  const int size = parse_key_text(text.c_str(), key);
  if (size == 0)
    throw std::runtime_error("the key file " + path + " holds no key: 32 to 128 hex digits expected");
  return {key, key + size};
}

// Everything the network thread owns, and the few things it shares behind `mutex`.
struct Ers7Body::Link {
  explicit Link(const Ers7BodyConfig& c) : config(c), session(config.key, mac), input(kInputBytes) {
    wake_fd = eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
    frame_fd = eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
    if (wake_fd < 0 || frame_fd < 0) throw std::runtime_error("eventfd failed");
    image.resize(3 * ers7::kCameraWidth * ers7::kCameraHeight);
  }
  ~Link() {
    close_socket();
    ::close(wake_fd);
    ::close(frame_fd);
  }

  void run();
  bool connect_socket();
  void serve();
  void close_socket() {
    std::lock_guard lock(session_mutex);
    if (fd >= 0) ::close(fd);
    fd = -1;
    commands_at_once = false;
  }
  void go_down(const char* why);
  // Seals a frame with the session (seal(out) gives its size) and sends it whole.
  template <class Seal>
  bool seal_and_send(Seal seal) {
    std::lock_guard lock(session_mutex);
    return send_bytes(out, seal(out));
  }
  bool send_bytes(const Frame& frame, int size);
  bool take_pending_command(Command& command);
  bool send_command_at_once();
  bool read_input();
  void take_frames();
  void on_frame(const FrameView& view);
  void on_session_frame(const FrameView& view);
  void on_camera_chunk(const CameraChunk& chunk);
  void detect_ball();
  void send_due(Clock::time_point now);
  void wake() {
    const std::uint64_t one = 1;
    [[maybe_unused]] const auto written = ::write(wake_fd, &one, sizeof one);
  }
  // The dog sends a sensor frame every 32 ms and hears nothing back for most of them.
  // Linux would hold the ACK for such a frame (delayed ACK, 40 ms or more) hoping to
  // send it with data, and a sender that waits for ACKs before sending more (Nagle's
  // rule, which a robot's stack may keep: OPEN-R's IPStack has no TCP_NODELAY) holds
  // its next frame until that ACK comes: a frame one period late. So the PC acknowledges
  // every read at once. Linux forgets TCP_QUICKACK as it goes: set it on every read.
  void acknowledge_at_once() {
    const int yes = 1;
    setsockopt(fd, IPPROTO_TCP, TCP_QUICKACK, &yes, sizeof yes);
  }
  // A sensor frame is waiting: frame_fd is readable (under `mutex`).
  void signal_frame() {
    const std::uint64_t one = 1;
    [[maybe_unused]] const auto written = ::write(frame_fd, &one, sizeof one);
  }
  void clear_frame_signal() {
    std::uint64_t count = 0;
    [[maybe_unused]] const auto got = ::read(frame_fd, &count, sizeof count);
  }

  Ers7BodyConfig config;
  // The robot's own HMAC-SHA-256 (robot/protocol/sha256.hpp), which allocates nothing,
  // so the caller's real-time thread can seal a command; test/ers7/test_crypto.cpp
  // checks it against OpenSSL's.
  protocol::BuiltinMac mac;
  // The session (its sequence numbers and replay window) and every write to the socket,
  // from the network thread or from the caller sending a command at once. Held for one
  // seal and one send; the caller only ever tries it.
  std::mutex session_mutex;
  PcSession session;
  std::atomic<bool> running{false};
  int wake_fd = -1;
  int frame_fd = -1;

  // Shared with the caller's thread.
  mutable std::mutex mutex;
  std::condition_variable frame_ready;
  Ring<hal::SensorUpdate, 8> frames;
  Ring<actions::ActionEvent, 32> events;
  bool command_pending = false;
  actions::Action pending_action = actions::kNone;
  std::uint32_t answers_frame = 0;
  std::uint32_t last_frame_read = 0;
  LinkHealth health;
  Frame command_out{};                         // the caller's sealed command (under session_mutex)
  bool commands_at_once = false;               // the session is up on this socket (under session_mutex)
  std::atomic<bool> command_cut_short{false};  // the caller wrote part of a command: resynchronise

  // The network thread's own.
  enum class Stage { kAwaitChallenge, kAwaitWelcome, kUp } stage = Stage::kAwaitChallenge;
  int fd = -1;
  std::vector<std::uint8_t> input;
  std::size_t input_size = 0;
  Frame out{};
  std::uint32_t last_robot_sequence = 0;
  Clock::time_point handshake_deadline, last_heard, next_heartbeat;
  double round_trip_sum_ms = 0.0;
  std::vector<std::uint8_t> image;
  std::uint32_t image_number = 0;
  int image_width = 0, image_height = 0;
  long image_received = 0;
  vision::BallDetector detector;
  cv::Mat bgr, scratch;
  hal::BallSighting ball;
  Clock::time_point ball_time;
};

void Ers7Body::Link::run() {
  auto backoff = kFirstBackoff;
  while (running) {
    if (connect_socket()) {
      serve();
      backoff = kFirstBackoff;
    }
    const auto until = Clock::now() + backoff;
    while (running && Clock::now() < until) std::this_thread::sleep_for(10ms);
    backoff = std::min<std::chrono::milliseconds>(backoff * 2, kLongestBackoff);
  }
}

bool Ers7Body::Link::connect_socket() {
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  if (getaddrinfo(config.host.c_str(), std::to_string(config.port).c_str(), &hints, &found) != 0 || !found) {
    go_down("cannot resolve the robot's address");
    return false;
  }
  {
    std::lock_guard lock(session_mutex);
    fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  }
  const int rc = fd < 0 ? -1 : ::connect(fd, found->ai_addr, found->ai_addrlen);
  freeaddrinfo(found);
  if (fd < 0 || (rc != 0 && errno != EINPROGRESS)) {
    go_down("cannot connect to the robot");
    return false;
  }
  pollfd p{fd, POLLOUT, 0};
  int error = 0;
  socklen_t length = sizeof error;
  if (::poll(&p, 1, static_cast<int>(kConnectTimeout.count())) != 1 ||
      getsockopt(fd, SOL_SOCKET, SO_ERROR, &error, &length) != 0 || error != 0) {
    go_down("the robot does not answer on its port");
    return false;
  }
  const int yes = 1;
  setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &yes, sizeof yes);  // a command must not wait for more bytes
  return true;
}

void Ers7Body::Link::go_down(const char* why) {
  close_socket();
  std::lock_guard lock(mutex);
  health.state = health.connects > 0 ? LinkState::kDown : LinkState::kConnecting;
  health.last_problem = why;
  frames.clear();
  clear_frame_signal();
}

bool Ers7Body::Link::send_bytes(const Frame& frame, int size) {
  int sent = 0;
  const auto deadline = Clock::now() + 200ms;
  while (sent < size) {
    const ssize_t n = ::send(fd, frame.data() + sent, static_cast<std::size_t>(size - sent), MSG_NOSIGNAL);
    if (n > 0) {
      sent += static_cast<int>(n);
      continue;
    }
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK) && Clock::now() < deadline) {
      pollfd p{fd, POLLOUT, 0};
      ::poll(&p, 1, 10);
      continue;
    }
    return false;
  }
  std::lock_guard lock(mutex);
  health.bytes_sent += size;
  return true;
}

void Ers7Body::Link::serve() {
  input_size = 0;
  stage = Stage::kAwaitChallenge;
  last_robot_sequence = 0;
  image_received = 0;
  const auto start = Clock::now();
  handshake_deadline = start + kHandshakeTimeout;
  last_heard = start;
  if (!seal_and_send([&](Frame& f) { return session.hello(f, config.camera_fps, config.camera_scale); })) {
    go_down("cannot send the hello");
    return;
  }
  while (running && fd >= 0) {
    pollfd p[2] = {{fd, POLLIN, 0}, {wake_fd, POLLIN, 0}};
    ::poll(p, 2, 10);
    if (p[1].revents & POLLIN) {
      std::uint64_t count = 0;
      [[maybe_unused]] const auto got = ::read(wake_fd, &count, sizeof count);
    }
    if (command_cut_short.exchange(false)) return go_down("a command went out only in part");
    if ((p[0].revents & (POLLIN | POLLHUP | POLLERR)) && !read_input()) return;
    take_frames();
    if (fd < 0) return;
    const auto now = Clock::now();
    if (stage != Stage::kUp && now > handshake_deadline)
      return go_down("the handshake did not complete in 1 s");
    if (stage == Stage::kUp && now - last_heard > config.silence_timeout)
      return go_down("the robot fell silent");
    if (stage == Stage::kUp) send_due(now);
  }
  close_socket();
}

bool Ers7Body::Link::read_input() {
  if (input_size == input.size()) input_size = 0;  // cannot happen with frames bounded; never grow
  const ssize_t n = ::recv(fd, input.data() + input_size, input.size() - input_size, MSG_DONTWAIT);
  if (n > 0) {
    acknowledge_at_once();
    input_size += static_cast<std::size_t>(n);
    std::lock_guard lock(mutex);
    health.bytes_received += n;
    return true;
  }
  if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) return true;
  go_down(n == 0 ? "the robot closed the connection" : "the connection failed");
  return false;
}

// Every whole frame in the input; a bad one costs a resynchronisation, not the link.
void Ers7Body::Link::take_frames() {
  std::size_t at = 0;
  while (at < input_size && fd >= 0) {
    FrameView view{};
    const int left = static_cast<int>(input_size - at);
    const ParseResult result = parse_frame(input.data() + at, left, &view);
    if (result == kNeedMore) break;
    if (result == kParsed) {
      on_frame(view);
      at += static_cast<std::size_t>(view.frame_size);
      continue;
    }
    {
      std::lock_guard lock(mutex);
      ++(result == kBadCrc ? health.rejected_crc : health.rejected_malformed);
    }
    at += static_cast<std::size_t>(resync_offset(input.data() + at, left));
  }
  if (fd < 0) return;
  std::memmove(input.data(), input.data() + at, input_size - at);
  input_size -= at;
}

void Ers7Body::Link::on_frame(const FrameView& view) {
  if (stage == Stage::kAwaitChallenge && view.type == kChallenge) {
    bool answered = true;
    const bool sent = seal_and_send([&](Frame& f) {
      const int size = session.answer_challenge(view, f);
      answered = size > 0;
      return size;
    });
    if (!answered) return go_down("the robot failed the handshake: wrong key?");
    if (!sent) return go_down("cannot send the response");
    stage = Stage::kAwaitWelcome;
    return;
  }
  if (stage == Stage::kAwaitWelcome && view.type == kWelcome) {
    Welcome welcome{};
    {
      std::lock_guard lock(session_mutex);
      commands_at_once = session.accept_welcome(view, welcome);
    }
    if (!commands_at_once) return go_down("the robot's welcome is not authentic");
    stage = Stage::kUp;
    last_robot_sequence = view.sequence;
    last_heard = Clock::now();
    next_heartbeat = last_heard;
    std::lock_guard lock(mutex);
    health.state = LinkState::kUp;
    health.reconnects += health.connects > 0;
    ++health.connects;
    health.camera_fps = welcome.camera_fps;
    health.camera_width = welcome.camera_width;
    health.camera_height = welcome.camera_height;
    health.last_problem.clear();
    return;
  }
  if (stage != Stage::kUp) {
    std::lock_guard lock(mutex);
    ++health.rejected_unauthenticated;
    return;
  }
  on_session_frame(view);
}

void Ers7Body::Link::on_session_frame(const FrameView& view) {
  Verdict verdict;
  {
    std::lock_guard lock(session_mutex);
    verdict = session.open(view);
  }
  if (verdict != Verdict::kAccepted) {
    std::lock_guard lock(mutex);
    ++(verdict == Verdict::kReplayed ? health.rejected_replayed : health.rejected_unauthenticated);
    return;
  }
  last_heard = Clock::now();
  openr::LinkSensorFrame sensor;
  actions::ActionEvent event;
  Health robot_health;
  Pong pong;
  CameraChunk chunk;
  std::unique_lock lock(mutex);
  ++health.frames_received;
  if (view.sequence > last_robot_sequence + 1) health.frames_lost += view.sequence - last_robot_sequence - 1;
  last_robot_sequence = std::max(last_robot_sequence, view.sequence);
  if (Clock::now() - ball_time > kBallForgottenAfter) ball = {};
  if (decode_sensor(view, &sensor)) {
    hal::SensorUpdate frame;
    convert(sensor, ball, frame);
    frames.push(frame);
    ++health.sensor_frames;
    signal_frame();
    frame_ready.notify_one();
  } else if (decode_event(view, &event)) {
    events.push(event);
  } else if (decode_health(view, &robot_health)) {
    health.robot_rejected = std::max<long long>(health.robot_rejected, robot_health.rejected);
    health.robot_report = robot_health.report;
  } else if (decode_pong(view, &pong)) {
    health.round_trip_ms = static_cast<double>(now_us() - pong.pc_time_us) / 1000.0;
    round_trip_sum_ms += health.round_trip_ms;
    health.round_trip_mean_ms = round_trip_sum_ms / static_cast<double>(++health.pongs);
    health.robot_rejected = std::max<long long>(health.robot_rejected, pong.rejected);
  } else if (decode_camera_chunk(view, &chunk)) {
    lock.unlock();
    on_camera_chunk(chunk);
  } else {
    ++health.rejected_invalid;
  }
}

// Chunks of one image arrive in any order, each once; an image that misses one is dropped
// when the next begins.
void Ers7Body::Link::on_camera_chunk(const CameraChunk& chunk) {
  if (chunk.image_number != image_number || chunk.width != image_width || chunk.height != image_height) {
    image_number = chunk.image_number;
    image_width = chunk.width;
    image_height = chunk.height;
    image_received = 0;
  }
  std::memcpy(image.data() + chunk.offset, chunk.data, static_cast<std::size_t>(chunk.size));
  image_received += chunk.size;
  if (image_received == 3L * image_width * image_height) detect_ball();
}

void Ers7Body::Link::detect_ball() {
  const int plane = image_width * image_height;
  const cv::Mat y(image_height, image_width, CV_8UC1, image.data());
  const cv::Mat cr(image_height, image_width, CV_8UC1, image.data() + plane);
  const cv::Mat cb(image_height, image_width, CV_8UC1, image.data() + 2 * plane);
  vision::ycrcb_planes_to_bgr(y, cr, cb, bgr, scratch);
  if (config.on_camera_image) config.on_camera_image(bgr);
  // The colour box is the same at any scale; the noise floor shrinks with the pixel count.
  vision::BallColourRange range = detector.range();
  const int scale = ers7::kCameraWidth / image_width;
  range.min_pixels = std::max(3, vision::BallColourRange{}.min_pixels / (scale * scale));
  detector.set_range(range);
  const hal::BallSighting seen = detector.detect(bgr);
  std::lock_guard lock(mutex);
  ball = seen;
  ball_time = Clock::now();
  ++health.camera_images;
  health.balls_seen += seen.seen;
  image_received = 0;
}

// The pending command, if there is one, for whichever thread sends it (under `mutex`).
bool Ers7Body::Link::take_pending_command(Command& command) {
  if (!command_pending) return false;
  command.command.kind = openr::kCommandAction;
  command.command.action = pending_action;
  command.answers_frame = answers_frame;
  command_pending = false;
  return true;
}

// The pending command, sealed and sent by the caller's thread. False when the network
// thread must be woken to send it; true when it went out, or the network thread had
// already taken it.
bool Ers7Body::Link::send_command_at_once() {
  std::unique_lock session_lock(session_mutex, std::try_to_lock);
  if (!session_lock.owns_lock() || !commands_at_once || fd < 0) return false;
  pollfd p{fd, POLLOUT, 0};
  if (::poll(&p, 1, 0) != 1 || !(p.revents & POLLOUT)) return false;  // room for a whole command
  Command command{};
  {
    std::lock_guard lock(mutex);
    if (!take_pending_command(command)) return true;  // the network thread has it
  }
  const int size = session.seal_command(command, command_out);
  const ssize_t n =
      ::send(fd, command_out.data(), static_cast<std::size_t>(size), MSG_DONTWAIT | MSG_NOSIGNAL);
  std::lock_guard lock(mutex);
  if (n == size) {
    health.bytes_sent += size;
    ++health.commands_sent_at_once;
    return true;
  }
  // Not sent: the network thread sends it (the sequence number it used is skipped). Only
  // part of it (never seen with room for it): the stream is broken, the session starts again.
  if (n <= 0) command_pending = true;
  if (n > 0) command_cut_short = true;
  return false;
}

void Ers7Body::Link::send_due(Clock::time_point now) {
  Command command{};
  bool have_command = false;
  {
    std::lock_guard lock(mutex);
    have_command = take_pending_command(command);
    health.commands_sent_later += have_command;
  }
  if (have_command && !seal_and_send([&](Frame& f) { return session.seal_command(command, f); }))
    return go_down("cannot send a command");
  if (now >= next_heartbeat) {
    next_heartbeat = now + kHeartbeatEvery;
    if (!seal_and_send([&](Frame& f) { return session.seal_heartbeat({now_us()}, f); }))
      return go_down("cannot send a heartbeat");
  }
}

// ---- the HAL ----

Ers7Body::Ers7Body(Ers7BodyConfig config) : config_(std::move(config)) {}

// Shutting down from any state but shut down succeeds, so there is nothing to report.
Ers7Body::~Ers7Body() {
  if (health() != hal::Health::kShutDown) static_cast<void>(shutdown());
}

namespace {

// What is wrong with the configuration, or "" when nothing is.
std::string config_problem(const Ers7BodyConfig& config) {
  if (config.key.size() < 16 || config.key.size() > kMaxKeyBytes)
    return "the link key must be 16 to 64 bytes";
  const int s = config.camera_scale;
  if (s != 1 && s != 2 && s != 4) return "camera scale must be 1, 2 or 4";
  if (config.camera_fps < 0 || config.camera_fps > ers7::kCameraFps) return "camera fps 0..30";
  return "";
}

}  // namespace

hal::Result Ers7Body::on_configure() {
  if (const std::string problem = config_problem(config_); !problem.empty())
    return hal::Result::failure(problem);
  try {
    link_ = std::make_unique<Link>(config_);
  } catch (const std::exception& e) {
    return hal::Result::error(std::string("cannot set up the link: ") + e.what());
  }
  return hal::Result::success();
}

hal::Result Ers7Body::on_start() {
  link_->running = true;
  try {
    thread_ = std::thread([this] { link_->run(); });
  } catch (const std::system_error& e) {
    link_->running = false;
    return hal::Result::error(std::string("cannot start the link's thread: ") + e.what());
  }
  return hal::Result::success();
}

hal::Result Ers7Body::on_stop() {
  halt_link();
  return hal::Result::success();
}

hal::Result Ers7Body::on_shutdown() {
  halt_link();
  link_.reset();
  return hal::Result::success();
}

void Ers7Body::halt_link() {
  if (!thread_.joinable()) return;
  link_->running = false;
  link_->wake();
  thread_.join();
  link_->close_socket();
}

bool Ers7Body::read_update(hal::SensorUpdate& frame) noexcept {
  if (!link_ || health() != hal::Health::kRunning) return false;
  std::lock_guard lock(link_->mutex);
  if (!link_->frames.pop(frame)) return false;
  if (link_->frames.empty()) link_->clear_frame_signal();
  link_->last_frame_read = static_cast<std::uint32_t>(frame.frame_number - (ers7::kFramesPerUpdate - 1));
  return true;
}

// The command goes out from this thread when it can, without waking the network thread:
// on a busy machine that wake-up is one more chance to wait for a core (docs/protocol.md,
// the round trip). When the session is busy (a camera chunk being opened, a heartbeat
// being sent) or the socket full, the network thread sends it as before.
void Ers7Body::command(actions::Action action) noexcept {
  if (!link_) return;
  {
    std::lock_guard lock(link_->mutex);
    link_->command_pending = true;
    link_->pending_action = action;
    link_->answers_frame = link_->last_frame_read;
  }
  if (!link_->send_command_at_once()) link_->wake();
}

bool Ers7Body::poll_event(actions::ActionEvent& event) noexcept {
  if (!link_) return false;
  std::lock_guard lock(link_->mutex);
  return link_->events.pop(event);
}

bool Ers7Body::frame_waiting() const noexcept {
  if (!link_) return false;
  std::lock_guard lock(link_->mutex);
  return !link_->frames.empty();
}

int Ers7Body::frame_fd() const noexcept { return link_ ? link_->frame_fd : -1; }

bool Ers7Body::wait_for_update(std::chrono::milliseconds timeout) {
  if (!link_) return false;
  std::unique_lock lock(link_->mutex);
  return link_->frame_ready.wait_for(lock, timeout, [this] { return !link_->frames.empty(); });
}

LinkHealth Ers7Body::link_health() const {
  if (!link_) return {};
  std::lock_guard lock(link_->mutex);
  return link_->health;
}

}  // namespace klopfdog::ers7_link
