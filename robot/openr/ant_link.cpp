#include "ant_link.hpp"

#include <OPENR/OSyslog.h>
#include <string.h>

namespace klopfdog {
namespace openr {

using namespace protocol;

namespace {
const int kWatchdogMs = 500;
/* antStackRef takes a char*, not a const char*. */
char kIpStackName[] = "IPStack";
const int kChunkFrameBytes = kHeaderBytes + kCameraChunkHeaderBytes + kCameraChunkDataBytes + kTrailerBytes;
}  // namespace

AntLink::AntLink(LinkMailbox& mailbox)
    : mailbox_(&mailbox),
      send_buffer_(0),
      receive_buffer_(0),
      carried_(0),
      port_(0),
      started_(false),
      connected_(false),
      sending_(false),
      closing_(false),
      camera_due_(false),
      session_lost_(false),
      config_(default_link_config()),
      state_(kAwaitHello),
      send_sequence_(0),
      challenge_pending_(false),
      welcome_pending_(false),
      pong_pending_(false),
      sessions_(0),
      bytes_sent_(0),
      camera_fps_(0),
      camera_scale_(2),
      image_width_(0),
      image_height_(0),
      image_bytes_(0),
      image_sent_(0),
      image_number_(0),
      image_frame_(0),
      layers_seen_(0),
      camera_credit_(0),
      images_sent_(0),
      clock_(0) {
  entries_.listen = entries_.receive = entries_.send = entries_.close = UNDEF;
  memset(rejected_, 0, sizeof rejected_);
  memset(session_key_, 0, sizeof session_key_);
  memset(sent_, 0, sizeof sent_);
  memset(pump_times_, 0, sizeof pump_times_);
  memset(&round_trips_, 0, sizeof round_trips_);
  memset(&pong_, 0, sizeof pong_);
}

bool AntLink::start(OID& self, const Entries& entries, Port port, const LinkConfig& config) {
  self_ = self;
  entries_ = entries;
  port_ = port;
  config_ = config;
  nonces_.stir(config_.nonce_seed, sizeof config_.nonce_seed);
  if (config_.key_size == 0)
    OSYSLOG1((osyslogWARNING, "klopfdog: no link key configured; every PC is refused"));
  stack_ = antStackRef(kIpStackName);
  antEnvCreateSharedBufferMsg send_msg(kSendBytes);
  antEnvCreateSharedBufferMsg receive_msg(kReceiveBytes);
  antEnvCreateEndpointMsg endpoint_msg(EndpointType_TCP, kSendBytes + kReceiveBytes);
  send_msg.Call(stack_, sizeof send_msg);
  receive_msg.Call(stack_, sizeof receive_msg);
  endpoint_msg.Call(stack_, sizeof endpoint_msg);
  if (send_msg.error != ANT_SUCCESS || receive_msg.error != ANT_SUCCESS ||
      endpoint_msg.error != ANT_SUCCESS) {
    OSYSLOG1((osyslogERROR, "klopfdog: the network stack refused buffers or an endpoint"));
    return false;
  }
  send_msg.buffer.Map();
  receive_msg.buffer.Map();
  send_buffer_ = static_cast<byte*>(send_msg.buffer.GetAddress());
  receive_buffer_ = static_cast<byte*>(receive_msg.buffer.GetAddress());
  endpoint_ = endpoint_msg.moduleRef;
  started_ = true;
  listen();
  return true;
}

void AntLink::stop() {
  if (started_ && connected_) close();
  started_ = false;
}

long AntLink::rejected_total() const {
  long total = 0;
  for (int i = 0; i < kRejectReasonCount; ++i) total += rejected_[i];
  return total;
}

bool AntLink::take_session_lost() {
  const bool lost = session_lost_;
  session_lost_ = false;
  return lost;
}

/* ---- the connection ---- */

void AntLink::listen() {
  TCPEndpointListenMsg msg(endpoint_, IP_ADDR_ANY, port_);
  msg.continuation = this;
  msg.Send(stack_, self_, entries_.listen, sizeof msg);
}

void AntLink::receive() {
  TCPEndpointReceiveMsg msg(endpoint_, receive_buffer_ + carried_, 1, kReceiveBytes - carried_);
  msg.continuation = this;
  msg.Send(stack_, self_, entries_.receive, sizeof msg);
}

void AntLink::close() {
  if (closing_) return;
  closing_ = true;
  connected_ = false;
  end_session();
  TCPEndpointCloseMsg msg(endpoint_);
  msg.continuation = this;
  msg.Send(stack_, self_, entries_.close, sizeof msg);
}

void AntLink::end_session() {
  if (state_ == kEstablished) session_lost_ = true;
  state_ = kAwaitHello;
  memset(session_key_, 0, sizeof session_key_);
  replay_.reset();
  challenge_pending_ = welcome_pending_ = pong_pending_ = false;
  image_bytes_ = image_sent_ = 0;
}

void AntLink::on_listen(ANTENVMSG m) {
  TCPEndpointListenMsg* msg = static_cast<TCPEndpointListenMsg*>(antEnvMsg::Receive(m));
  if (!started_) return;
  if (msg->error != TCP_SUCCESS) {
    listen();
    return;
  }
  connected_ = true;
  carried_ = 0;
  end_session();
  OSYSLOG1((osyslogINFO, "klopfdog: a PC connected; waiting for its hello"));
  receive();
}

void AntLink::on_receive(ANTENVMSG m) {
  TCPEndpointReceiveMsg* msg = static_cast<TCPEndpointReceiveMsg*>(antEnvMsg::Receive(m));
  if (!connected_) return;
  if (msg->error != TCP_SUCCESS) {
    close();
    return;
  }
  const int total = carried_ + msg->sizeMin;
  const int used = take_frames(total);
  carried_ = total - used;
  if (carried_ > 0) memmove(receive_buffer_, receive_buffer_ + used, static_cast<size_t>(carried_));
  if (connected_) {
    receive();
    flush();
  }
}

void AntLink::on_send(ANTENVMSG m) {
  TCPEndpointSendMsg* msg = static_cast<TCPEndpointSendMsg*>(antEnvMsg::Receive(m));
  sending_ = false;
  if (connected_ && msg->error != TCP_SUCCESS) {
    close();
    return;
  }
  /* What came while this send was out (a sensor frame among it, when a pong or a camera
   * chunk went just before the pump) goes now, not with the next pump 32 ms later; and the
   * pump's camera chunks, if they are still due. The camera keeps to its pace: one budget
   * of chunks per pump and per receive. */
  flush(camera_due_);
}

void AntLink::on_close(ANTENVMSG m) {
  antEnvMsg::Receive(m);
  closing_ = false;
  if (started_) listen();
}

/* ---- frames in ---- */

/* Handles every whole frame in the receive buffer; returns the bytes used. A bad
 * header costs one resynchronisation to the next magic, never the connection. */
int AntLink::take_frames(int available) {
  int at = 0;
  while (at < available && connected_) {
    FrameView view;
    const ParseResult result = parse_frame(receive_buffer_ + at, available - at, &view);
    if (result == kNeedMore) break;
    if (result == kParsed) {
      handle(view);
      at += view.frame_size;
      continue;
    }
    reject(result == kBadCrc ? kRejectCrc : kRejectMalformed);
    at += resync_offset(receive_buffer_ + at, available - at);
  }
  return at;
}

void AntLink::handle(const FrameView& view) {
  if (!direction_allows(view.type, kToRobot)) {
    reject(kRejectUnauthenticated);
  } else if (view.type == kHello) {
    handle_hello(view);
  } else if (view.type == kResponse) {
    handle_response(view);
  } else if (state_ != kEstablished) {
    reject(kRejectUnauthenticated);
  } else {
    handle_session_frame(view);
  }
}

void AntLink::handle_hello(const FrameView& view) {
  Hello hello;
  if (state_ != kAwaitHello || view.sequence != 0 || config_.key_size == 0) {
    reject(kRejectUnauthenticated);
    return;
  }
  if (!decode_hello(view, &hello)) {
    reject(kRejectInvalid);
    return;
  }
  hello_ = hello;
  nonces_.stir(hello.client_nonce, kNonceBytes);
  nonces_.draw(challenge_.server_nonce, kNonceBytes);
  handshake_value(kRobotProofLabel, config_.key, config_.key_size, hello_.client_nonce,
                  challenge_.server_nonce, mac_, challenge_.robot_proof);
  state_ = kAwaitResponse;
  challenge_pending_ = true;
}

void AntLink::handle_response(const FrameView& view) {
  Response response;
  if (state_ != kAwaitResponse || view.sequence != 0 || !decode_response(view, &response)) {
    reject(kRejectUnauthenticated);
    return;
  }
  uint8_t expected[kProofBytes];
  handshake_value(kPcProofLabel, config_.key, config_.key_size, hello_.client_nonce, challenge_.server_nonce,
                  mac_, expected);
  if (!equal_in_constant_time(expected, response.pc_proof, kProofBytes)) {
    /* Whoever this is does not hold the key: nothing more for them on this connection. */
    reject(kRejectUnauthenticated);
    OSYSLOG1((osyslogWARNING, "klopfdog: a PC failed the handshake; disconnecting"));
    close();
    return;
  }
  handshake_value(kSessionKeyLabel, config_.key, config_.key_size, hello_.client_nonce,
                  challenge_.server_nonce, mac_, session_key_);
  state_ = kEstablished;
  send_sequence_ = 0;
  replay_.reset();
  welcome_pending_ = true;
  ++sessions_;
  /* The PC wishes; the robot's configuration is the ceiling. */
  camera_fps_ = hello_.camera_fps < config_.camera_fps ? hello_.camera_fps : config_.camera_fps;
  camera_scale_ = hello_.camera_scale > config_.camera_scale ? hello_.camera_scale : config_.camera_scale;
  camera_credit_ = 1000;
  OSYSLOG1((osyslogINFO, "klopfdog: the PC is authenticated"));
}

void AntLink::handle_session_frame(const FrameView& view) {
  if (!mac_valid(view, kToRobot, session_key_, mac_)) {
    reject(kRejectUnauthenticated);
    return;
  }
  Command command;
  Heartbeat heartbeat;
  const bool valid =
      view.type == kCommand ? decode_command(view, &command) : decode_heartbeat(view, &heartbeat);
  if (!valid) {
    reject(kRejectInvalid);
    return;
  }
  /* Only an authentic frame may move the window: a forged one must not block real ones. */
  if (!replay_.accept(view.sequence)) {
    reject(kRejectReplayed);
    return;
  }
  if (view.type == kCommand) {
    mailbox_->post_command(command.command);
    note_round_trip(command.answers_frame);
    return;
  }
  LinkCommand beat;
  beat.kind = kCommandHeartbeat;
  beat.action = actions::kNone;
  mailbox_->post_command(beat);
  pong_.pc_time_us = heartbeat.pc_time_us;
  pong_pending_ = true;
}

void AntLink::note_round_trip(uint32_t answers_frame) {
  if (clock_ == 0 || answers_frame == 0) return;
  const SentFrame& sent = sent_[answers_frame % kSendTimes];
  if (sent.frame_number != answers_frame) return;
  const uint32_t us = clock_->now_us() - sent.time_us;
  RoundTripStats& s = round_trips_;
  s.last_us = us;
  s.min_us = s.count == 0 || us < s.min_us ? us : s.min_us;
  s.max_us = us > s.max_us ? us : s.max_us;
  const uint32_t bucket = us / RoundTripStats::kBucketUs;
  ++s.histogram[bucket < RoundTripStats::kBuckets ? bucket : RoundTripStats::kBuckets - 1];
  ++s.count;
  pong_.roundtrip_us = us;
}

/* ---- frames out ---- */

void AntLink::pump() {
  /* The round trip starts here, when the object hands its frame over, even if a send
   * still out makes the frame wait. */
  const long posted = mailbox_->sensor_frames();
  PumpTime& pumped = pump_times_[posted % kSendTimes];
  pumped.posted = posted;
  pumped.time_us = clock_ ? clock_->now_us() : 0;
  const long credit = camera_credit_ + static_cast<long>(ers7::kSensorUpdateMs) * camera_fps_;
  camera_credit_ = credit < 2000 ? credit : 2000;
  if (state_ != kEstablished) {
    LinkSensorFrame frame;
    while (mailbox_->take_sensor_frame(&frame)) stir(frame);
  }
  /* The frame goes out on its own, the camera's chunks in the next send, once this one
   * is done: downscaling and sealing an image's chunks is not in the frame's way. */
  camera_due_ = true;
  flush(false);
}

/* The joints' and accelerometer's noise: the nonce pool's entropy on a real dog. */
void AntLink::stir(const LinkSensorFrame& frame) {
  nonces_.stir(reinterpret_cast<const uint8_t*>(&frame.samples[0]), sizeof frame.samples[0]);
}

int AntLink::append(int at, int type, int payload_size) {
  const uint32_t sequence = is_handshake(type) ? 0 : ++send_sequence_;
  const uint8_t* key = is_handshake(type) ? 0 : session_key_;
  return at + seal_frame(send_buffer_ + at, type, payload_size, sequence, kToPc, key, mac_);
}

int AntLink::append_handshake(int at) {
  if (!challenge_pending_) return at;
  challenge_pending_ = false;
  return append(at, kChallenge, encode_challenge(challenge_, send_buffer_ + at + kHeaderBytes));
}

int AntLink::append_session_frames(int at) {
  const int room = kSendBytes - kMaxFrameBytes;
  if (welcome_pending_) {
    Welcome welcome;
    welcome.camera_fps = camera_fps_;
    welcome.camera_scale = camera_scale_;
    welcome.camera_width = ers7::kCameraWidth / camera_scale_;
    /* The layer's last row is its tag, not pixels: the image has one row fewer. */
    welcome.camera_height = (ers7::kCameraHeight - 1) / camera_scale_;
    welcome.watchdog_ms = kWatchdogMs;
    at = append(at, kWelcome, encode_welcome(welcome, send_buffer_ + at + kHeaderBytes));
    welcome_pending_ = false;
  }
  LinkSensorFrame frame;
  while (at < room && mailbox_->take_sensor_frame(&frame)) {
    stir(frame);
    at = append(at, kSensor, encode_sensor(frame, send_buffer_ + at + kHeaderBytes));
    SentFrame& sent = sent_[frame.frame_number % kSendTimes];
    sent.frame_number = frame.frame_number;
    const long posted = mailbox_->sensor_frames() - mailbox_->sensor_frames_waiting();
    const PumpTime& pumped = pump_times_[posted % kSendTimes];
    sent.time_us = clock_ == 0 ? 0u : pumped.posted == posted ? pumped.time_us : clock_->now_us();
  }
  HealthReport report;
  if (at < room && mailbox_->take_health(&report)) {
    Health health;
    health.report = report;
    health.rejected = static_cast<uint32_t>(rejected_total());
    at = append(at, kHealth, encode_health(health, send_buffer_ + at + kHeaderBytes));
  }
  actions::ActionEvent event;
  while (at < room && mailbox_->take_action_event(&event)) {
    at = append(at, kEvent, encode_event(event, send_buffer_ + at + kHeaderBytes));
  }
  if (pong_pending_ && at < room) {
    pong_.rejected = static_cast<uint32_t>(rejected_total());
    at = append(at, kPong, encode_pong(pong_, send_buffer_ + at + kHeaderBytes));
    pong_pending_ = false;
  }
  return at;
}

void AntLink::flush(bool camera) {
  if (!connected_ || sending_ || closing_) return;
  int at = append_handshake(0);
  if (state_ == kEstablished) {
    at = append_session_frames(at);
    if (camera) {
      at = append_camera(at);
      camera_due_ = false;
    }
  }
  if (at == 0) return;
  TCPEndpointSendMsg msg(endpoint_, send_buffer_, at);
  msg.continuation = this;
  sending_ = true;
  bytes_sent_ += at;
  msg.Send(stack_, self_, entries_.send, sizeof msg);
}

/* ---- the camera ---- */

/* Takes the mailbox's latest layer, averaged down by the scale, as the image to send. */
void AntLink::snapshot_camera() {
  const CameraLayer& layer = mailbox_->latest_camera_layer();
  image_width_ = layer.width / camera_scale_;
  image_height_ = layer.height / camera_scale_;
  image_bytes_ = scale_camera_layer(layer, camera_scale_, image_);
  image_sent_ = 0;
  image_frame_ = layer.frame_number;
  ++image_number_;
}

/* One image every 1/fps at most, and never more than the per-pump budget of chunks. */
int AntLink::append_camera(int at) {
  if (camera_fps_ == 0) return at;
  if (image_sent_ >= image_bytes_ && camera_credit_ >= 1000 && mailbox_->camera_layers() > layers_seen_) {
    layers_seen_ = mailbox_->camera_layers();
    /* Keep the remainder, so that 8 fps averages 8 fps on a 32 ms pump. */
    camera_credit_ -= 1000;
    snapshot_camera();
  }
  int budget = kCameraBytesPerPump;
  while (image_sent_ < image_bytes_ && budget >= kChunkFrameBytes && at + kChunkFrameBytes <= kSendBytes) {
    CameraChunk chunk;
    chunk.image_number = image_number_;
    chunk.frame_number = image_frame_;
    chunk.width = image_width_;
    chunk.height = image_height_;
    chunk.offset = static_cast<uint32_t>(image_sent_);
    chunk.data = image_ + image_sent_;
    chunk.size = image_bytes_ - image_sent_ < kCameraChunkDataBytes ? image_bytes_ - image_sent_
                                                                    : kCameraChunkDataBytes;
    const int before = at;
    at = append(at, kCameraChunk, encode_camera_chunk(chunk, send_buffer_ + at + kHeaderBytes));
    budget -= at - before;
    image_sent_ += chunk.size;
    if (image_sent_ >= image_bytes_) ++images_sent_;
  }
  return at;
}

}  // namespace openr
}  // namespace klopfdog
