#include "wire.hpp"

#include <string.h>

#include "crc32.hpp"
#include "sha256.hpp"

namespace klopfdog {
namespace protocol {

namespace {

const int kSampleBytes = 33 * 4;
const int kSensorBytes = 12 + ers7::kFramesPerUpdate * kSampleBytes;
const int kMaxCameraWidth = ers7::kCameraWidth;
const int kMaxCameraHeight = ers7::kCameraHeight;

/* A bounds-checked little-endian cursor. Reading past the end sets `failed` and yields 0. */
class Writer {
 public:
  explicit Writer(uint8_t* out) : out_(out), at_(0) {}
  void u8(uint32_t v) { out_[at_++] = static_cast<uint8_t>(v); }
  void u16(uint32_t v) {
    u8(v);
    u8(v >> 8);
  }
  void u32(uint32_t v) {
    u16(v);
    u16(v >> 16);
  }
  void i32(int32_t v) { u32(static_cast<uint32_t>(v)); }
  void u64(uint64_t v) {
    u32(static_cast<uint32_t>(v));
    u32(static_cast<uint32_t>(v >> 32));
  }
  void bytes(const uint8_t* p, int n) {
    memcpy(out_ + at_, p, static_cast<size_t>(n));
    at_ += n;
  }
  int size() const { return at_; }

 private:
  uint8_t* out_;
  int at_;
};

class Reader {
 public:
  explicit Reader(const FrameView& view)
      : in_(view.payload), size_(view.payload_size), at_(0), failed_(false) {}
  uint32_t u8() {
    if (at_ + 1 > size_) {
      failed_ = true;
      return 0;
    }
    return in_[at_++];
  }
  uint32_t u16() {
    const uint32_t lo = u8();
    return lo | (u8() << 8);
  }
  uint32_t u32() {
    const uint32_t lo = u16();
    return lo | (u16() << 16);
  }
  int32_t i32() { return static_cast<int32_t>(u32()); }
  uint64_t u64() {
    const uint64_t lo = u32();
    return lo | (static_cast<uint64_t>(u32()) << 32);
  }
  void bytes(uint8_t* p, int n) {
    if (at_ + n > size_) {
      failed_ = true;
      memset(p, 0, static_cast<size_t>(n));
      return;
    }
    memcpy(p, in_ + at_, static_cast<size_t>(n));
    at_ += n;
  }
  const uint8_t* rest() const { return in_ + at_; }
  int left() const { return size_ - at_; }
  /* Every byte read, none missing. */
  bool complete() const { return !failed_ && at_ == size_; }

 private:
  const uint8_t* in_;
  int size_;
  int at_;
  bool failed_;
};

bool zero_reserved(uint32_t v) { return v == 0; }
bool flag(uint32_t flags, int bit) { return (flags >> bit) & 1u; }

void put16(uint8_t* p, uint32_t v) {
  p[0] = static_cast<uint8_t>(v);
  p[1] = static_cast<uint8_t>(v >> 8);
}
void put32(uint8_t* p, uint32_t v) {
  put16(p, v);
  put16(p + 2, v >> 16);
}
uint32_t get16(const uint8_t* p) { return uint32_t(p[0]) | (uint32_t(p[1]) << 8); }
uint32_t get32(const uint8_t* p) { return get16(p) | (get16(p + 2) << 16); }

void compute_mac(const uint8_t* frame, int covered, Direction direction, const uint8_t* key,
                 const MacFunction& mac, uint8_t out[kSha256Bytes]) {
  const uint8_t label = static_cast<uint8_t>(direction);
  const uint8_t* pieces[2] = {&label, frame};
  const size_t sizes[2] = {1, static_cast<size_t>(covered)};
  mac.hmac(key, kKeyBytes, pieces, sizes, 2, out);
}

}  // namespace

const char* const kRobotProofLabel = "klopfdog robot";
const char* const kPcProofLabel = "klopfdog pc";
const char* const kSessionKeyLabel = "klopfdog session";

bool is_handshake(int type) { return type >= kHello && type <= kResponse; }

int payload_bytes_of(int type) {
  switch (type) {
    case kHello: return 20;
    case kChallenge: return kNonceBytes + kProofBytes;
    case kResponse: return kProofBytes;
    case kWelcome: return 10;
    case kCommand: return 8;
    case kHeartbeat: return 8;
    case kSensor: return kSensorBytes;
    case kHealth: return 20;
    case kEvent: return 8;
    case kPong: return 16;
    case kCameraChunk: return kCameraChunkHeaderBytes + kCameraChunkDataBytes;
    default: return -1;
  }
}

bool direction_allows(int type, Direction direction) {
  const bool to_robot = type == kHello || type == kResponse || type == kCommand || type == kHeartbeat;
  return payload_bytes_of(type) >= 0 && to_robot == (direction == kToRobot);
}

void BuiltinMac::hmac(const uint8_t* key, size_t key_size, const uint8_t* const* pieces, const size_t* sizes,
                      int count, uint8_t out[32]) const {
  HmacSha256 h(key, key_size);
  for (int i = 0; i < count; ++i) h.update(pieces[i], sizes[i]);
  h.finish(out);
}

const char* parse_result_name(ParseResult result) {
  static const char* const kNames[kParseResultCount] = {"parsed",   "need more",  "bad magic", "bad version",
                                                        "bad type", "bad length", "bad flags", "bad crc"};
  return result >= 0 && result < kParseResultCount ? kNames[result] : "unknown";
}

ParseResult parse_frame(const uint8_t* in, int available, FrameView* view) {
  if (available >= 1 && in[0] != 'K') return kBadMagic;
  if (available >= 2 && in[1] != 'D') return kBadMagic;
  if (available >= 3 && in[2] != kVersion) return kBadVersion;
  if (available >= 4 && payload_bytes_of(in[3]) < 0) return kBadType;
  if (available < kHeaderBytes) return kNeedMore;
  const int type = in[3];
  const int length = static_cast<int>(get16(in + 4));
  const int expected = payload_bytes_of(type);
  const bool length_ok =
      type == kCameraChunk ? length > kCameraChunkHeaderBytes && length <= expected : length == expected;
  if (length > kMaxPayloadBytes || !length_ok) return kBadLength;
  if (get16(in + 6) != 0) return kBadFlags;
  const int size = kHeaderBytes + length + kTrailerBytes;
  if (available < size) return kNeedMore;
  if (crc32(in, static_cast<size_t>(size - kCrcBytes)) != get32(in + size - kCrcBytes)) return kBadCrc;
  view->type = type;
  view->sequence = get32(in + 8);
  view->payload = in + kHeaderBytes;
  view->payload_size = length;
  view->frame = in;
  view->frame_size = size;
  return kParsed;
}

int resync_offset(const uint8_t* in, int available) {
  for (int at = 1; at < available; ++at) {
    if (in[at] == 'K' && (at + 1 == available || in[at + 1] == 'D')) return at;
  }
  return available;
}

int seal_frame(uint8_t* out, int type, int payload_size, uint32_t sequence, Direction direction,
               const uint8_t* session_key, const MacFunction& mac) {
  out[0] = 'K';
  out[1] = 'D';
  out[2] = kVersion;
  out[3] = static_cast<uint8_t>(type);
  put16(out + 4, static_cast<uint32_t>(payload_size));
  put16(out + 6, 0);
  put32(out + 8, sequence);
  const int covered = kHeaderBytes + payload_size;
  if (session_key != 0) {
    uint8_t full[kSha256Bytes];
    compute_mac(out, covered, direction, session_key, mac, full);
    memcpy(out + covered, full, kMacBytes);
  } else {
    memset(out + covered, 0, kMacBytes);
  }
  put32(out + covered + kMacBytes, crc32(out, static_cast<size_t>(covered + kMacBytes)));
  return covered + kTrailerBytes;
}

bool mac_valid(const FrameView& view, Direction direction, const uint8_t session_key[kKeyBytes],
               const MacFunction& mac) {
  const int covered = kHeaderBytes + view.payload_size;
  uint8_t full[kSha256Bytes];
  compute_mac(view.frame, covered, direction, session_key, mac, full);
  return equal_in_constant_time(full, view.frame + covered, kMacBytes);
}

bool ReplayWindow::accept(uint32_t sequence) {
  if (sequence == 0) return false;
  if (sequence > highest_) {
    const uint32_t shift = sequence - highest_;
    /* The old highest becomes bit shift-1 of the "seen below" set. */
    seen_below_ = shift >= 64 ? 0 : (seen_below_ << shift);
    if (highest_ != 0 && shift <= 64) seen_below_ |= static_cast<uint64_t>(1) << (shift - 1);
    highest_ = sequence;
    return true;
  }
  const uint32_t behind = highest_ - sequence; /* 0: the highest itself, a replay */
  if (behind == 0 || behind > 64) return false;
  const uint64_t bit = static_cast<uint64_t>(1) << (behind - 1);
  if (seen_below_ & bit) return false;
  seen_below_ |= bit;
  return true;
}

/* ---- payloads ---- */

int encode_hello(const Hello& hello, uint8_t* out) {
  Writer w(out);
  w.bytes(hello.client_nonce, kNonceBytes);
  w.u8(static_cast<uint32_t>(hello.camera_fps));
  w.u8(static_cast<uint32_t>(hello.camera_scale));
  w.u16(0);
  return w.size();
}

bool decode_hello(const FrameView& view, Hello* hello) {
  if (view.type != kHello) return false;
  Reader r(view);
  r.bytes(hello->client_nonce, kNonceBytes);
  hello->camera_fps = static_cast<int>(r.u8());
  hello->camera_scale = static_cast<int>(r.u8());
  const bool reserved = zero_reserved(r.u16());
  const int s = hello->camera_scale;
  return r.complete() && reserved && hello->camera_fps <= ers7::kCameraFps && (s == 1 || s == 2 || s == 4);
}

int encode_challenge(const Challenge& challenge, uint8_t* out) {
  Writer w(out);
  w.bytes(challenge.server_nonce, kNonceBytes);
  w.bytes(challenge.robot_proof, kProofBytes);
  return w.size();
}

bool decode_challenge(const FrameView& view, Challenge* challenge) {
  if (view.type != kChallenge) return false;
  Reader r(view);
  r.bytes(challenge->server_nonce, kNonceBytes);
  r.bytes(challenge->robot_proof, kProofBytes);
  return r.complete();
}

int encode_response(const Response& response, uint8_t* out) {
  Writer w(out);
  w.bytes(response.pc_proof, kProofBytes);
  return w.size();
}

bool decode_response(const FrameView& view, Response* response) {
  if (view.type != kResponse) return false;
  Reader r(view);
  r.bytes(response->pc_proof, kProofBytes);
  return r.complete();
}

int encode_welcome(const Welcome& welcome, uint8_t* out) {
  Writer w(out);
  w.u8(static_cast<uint32_t>(welcome.camera_fps));
  w.u8(static_cast<uint32_t>(welcome.camera_scale));
  w.u16(static_cast<uint32_t>(welcome.camera_width));
  w.u16(static_cast<uint32_t>(welcome.camera_height));
  w.u16(static_cast<uint32_t>(welcome.watchdog_ms));
  w.u16(0);
  return w.size();
}

bool decode_welcome(const FrameView& view, Welcome* welcome) {
  if (view.type != kWelcome) return false;
  Reader r(view);
  welcome->camera_fps = static_cast<int>(r.u8());
  welcome->camera_scale = static_cast<int>(r.u8());
  welcome->camera_width = static_cast<int>(r.u16());
  welcome->camera_height = static_cast<int>(r.u16());
  welcome->watchdog_ms = static_cast<int>(r.u16());
  const bool reserved = zero_reserved(r.u16());
  return r.complete() && reserved && welcome->camera_fps <= ers7::kCameraFps &&
         welcome->camera_width <= kMaxCameraWidth && welcome->camera_height <= kMaxCameraHeight;
}

int encode_command(const Command& command, uint8_t* out) {
  Writer w(out);
  w.u8(static_cast<uint32_t>(command.command.kind));
  w.u8(static_cast<uint32_t>(command.command.action));
  w.u16(0);
  w.u32(command.answers_frame);
  return w.size();
}

bool decode_command(const FrameView& view, Command* command) {
  if (view.type != kCommand) return false;
  Reader r(view);
  const uint32_t kind = r.u8();
  const uint32_t action = r.u8();
  const bool reserved = zero_reserved(r.u16());
  command->answers_frame = r.u32();
  if (!r.complete() || !reserved || kind > openr::kCommandHeartbeat || action >= actions::kActionCount)
    return false;
  command->command.kind = static_cast<openr::LinkCommandKind>(kind);
  command->command.action = static_cast<actions::Action>(action);
  return true;
}

int encode_heartbeat(const Heartbeat& heartbeat, uint8_t* out) {
  Writer w(out);
  w.u64(heartbeat.pc_time_us);
  return w.size();
}

bool decode_heartbeat(const FrameView& view, Heartbeat* heartbeat) {
  if (view.type != kHeartbeat) return false;
  Reader r(view);
  heartbeat->pc_time_us = r.u64();
  return r.complete();
}

int encode_pong(const Pong& pong, uint8_t* out) {
  Writer w(out);
  w.u64(pong.pc_time_us);
  w.u32(pong.rejected);
  w.u32(pong.roundtrip_us);
  return w.size();
}

bool decode_pong(const FrameView& view, Pong* pong) {
  if (view.type != kPong) return false;
  Reader r(view);
  pong->pc_time_us = r.u64();
  pong->rejected = r.u32();
  pong->roundtrip_us = r.u32();
  return r.complete();
}

int encode_sensor(const openr::LinkSensorFrame& frame, uint8_t* out) {
  Writer w(out);
  w.u32(frame.frame_number);
  w.u8(static_cast<uint32_t>(frame.sample_count));
  w.u8(static_cast<uint32_t>(frame.action));
  w.u8(frame.action_finished ? 1 : 0);
  w.u8(static_cast<uint32_t>(frame.key_pose));
  w.u8(frame.walking ? 1 : 0);
  w.u8(frame.settled ? 1 : 0);
  w.u8(static_cast<uint32_t>(frame.state));
  w.u8(0);
  for (int k = 0; k < ers7::kFramesPerUpdate; ++k) {
    const openr::LinkSample& s = frame.samples[k];
    for (int j = 0; j < ers7::kJointCount; ++j) w.i32(s.joint_urad[j]);
    for (int a = 0; a < 3; ++a) w.i32(s.accel_um_s2[a]);
    w.i32(s.head_touch);
    w.i32(s.back_front_touch);
    w.i32(s.back_middle_touch);
    w.i32(s.back_rear_touch);
    w.i32(s.chin);
    for (int leg = 0; leg < ers7::kLegCount; ++leg) w.i32(s.paw[leg]);
    w.i32(s.chest_um);
    w.i32(s.head_near_um);
    w.i32(s.head_far_um);
  }
  return w.size();
}

bool decode_sensor(const FrameView& view, openr::LinkSensorFrame* frame) {
  if (view.type != kSensor) return false;
  Reader r(view);
  frame->frame_number = r.u32();
  frame->sample_count = static_cast<int>(r.u8());
  const uint32_t action = r.u8();
  const uint32_t finished = r.u8();
  const uint32_t key_pose = r.u8();
  const uint32_t walking = r.u8();
  const uint32_t settled = r.u8();
  const uint32_t state = r.u8();
  const bool reserved = zero_reserved(r.u8());
  for (int k = 0; k < ers7::kFramesPerUpdate; ++k) {
    openr::LinkSample& s = frame->samples[k];
    for (int j = 0; j < ers7::kJointCount; ++j) s.joint_urad[j] = r.i32();
    for (int a = 0; a < 3; ++a) s.accel_um_s2[a] = r.i32();
    s.head_touch = r.i32();
    s.back_front_touch = r.i32();
    s.back_middle_touch = r.i32();
    s.back_rear_touch = r.i32();
    s.chin = r.i32();
    for (int leg = 0; leg < ers7::kLegCount; ++leg) s.paw[leg] = r.i32();
    s.chest_um = r.i32();
    s.head_near_um = r.i32();
    s.head_far_um = r.i32();
  }
  if (!r.complete() || !reserved || frame->sample_count != ers7::kFramesPerUpdate ||
      action >= actions::kActionCount || finished > 1 || walking > 1 || settled > 1 || key_pose > 255 ||
      state >= openr::kSafetyStateCount) {
    return false;
  }
  frame->action = static_cast<actions::Action>(action);
  frame->action_finished = finished != 0;
  frame->key_pose = static_cast<int>(key_pose);
  frame->walking = walking != 0;
  frame->settled = settled != 0;
  frame->state = static_cast<openr::SafetyState>(state);
  return true;
}

int encode_health(const Health& health, uint8_t* out) {
  const openr::HealthReport& h = health.report;
  Writer w(out);
  w.u32(h.frame_number);
  w.u8(static_cast<uint32_t>(h.state));
  w.u8((h.motor_power ? 1u : 0u) | (h.paused ? 2u : 0u) | (h.fallen ? 4u : 0u) |
       (h.emergency_stop ? 8u : 0u) | (h.battery_low ? 16u : 0u) | (h.over_temperature ? 32u : 0u) |
       (h.link_silent ? 64u : 0u));
  w.u8(static_cast<uint32_t>(h.battery_percent < 0 ? 0 : h.battery_percent > 100 ? 100 : h.battery_percent));
  w.u8(0);
  w.i32(static_cast<int32_t>(h.temperature_c * 100.0 + (h.temperature_c >= 0 ? 0.5 : -0.5)));
  w.u32(static_cast<uint32_t>(h.command_underruns));
  w.u32(health.rejected);
  return w.size();
}

bool decode_health(const FrameView& view, Health* health) {
  if (view.type != kHealth) return false;
  openr::HealthReport& h = health->report;
  Reader r(view);
  h.frame_number = r.u32();
  const uint32_t state = r.u8();
  const uint32_t flags = r.u8();
  h.battery_percent = static_cast<int>(r.u8());
  const bool reserved = zero_reserved(r.u8());
  h.temperature_c = r.i32() / 100.0;
  h.command_underruns = static_cast<long>(r.u32());
  health->rejected = r.u32();
  if (!r.complete() || !reserved || state >= openr::kSafetyStateCount || flags > 127 ||
      h.battery_percent > 100) {
    return false;
  }
  h.state = static_cast<openr::SafetyState>(state);
  h.motor_power = flag(flags, 0);
  h.paused = flag(flags, 1);
  h.fallen = flag(flags, 2);
  h.emergency_stop = flag(flags, 3);
  h.battery_low = flag(flags, 4);
  h.over_temperature = flag(flags, 5);
  h.link_silent = flag(flags, 6);
  return true;
}

int encode_event(const actions::ActionEvent& event, uint8_t* out) {
  Writer w(out);
  w.u8(static_cast<uint32_t>(event.kind));
  w.u8(static_cast<uint32_t>(event.action));
  w.u8(static_cast<uint32_t>(event.reason));
  w.u8(0);
  w.i32(static_cast<int32_t>(event.frame));
  return w.size();
}

bool decode_event(const FrameView& view, actions::ActionEvent* event) {
  if (view.type != kEvent) return false;
  Reader r(view);
  const uint32_t kind = r.u8();
  const uint32_t action = r.u8();
  const uint32_t reason = r.u8();
  const bool reserved = zero_reserved(r.u8());
  event->frame = r.i32();
  if (!r.complete() || !reserved || kind > actions::kRefused || action >= actions::kActionCount ||
      reason >= actions::kBlockCount) {
    return false;
  }
  event->kind = static_cast<actions::EventKind>(kind);
  event->action = static_cast<actions::Action>(action);
  event->reason = static_cast<actions::Block>(reason);
  return true;
}

int encode_camera_chunk(const CameraChunk& chunk, uint8_t* out) {
  Writer w(out);
  w.u32(chunk.image_number);
  w.u32(chunk.frame_number);
  w.u16(static_cast<uint32_t>(chunk.width));
  w.u16(static_cast<uint32_t>(chunk.height));
  w.u32(chunk.offset);
  w.bytes(chunk.data, chunk.size);
  return w.size();
}

bool decode_camera_chunk(const FrameView& view, CameraChunk* chunk) {
  if (view.type != kCameraChunk) return false;
  Reader r(view);
  chunk->image_number = r.u32();
  chunk->frame_number = r.u32();
  chunk->width = static_cast<int>(r.u16());
  chunk->height = static_cast<int>(r.u16());
  chunk->offset = r.u32();
  chunk->data = r.rest();
  chunk->size = r.left();
  const uint32_t image_bytes =
      3u * static_cast<uint32_t>(chunk->width) * static_cast<uint32_t>(chunk->height);
  return chunk->size > 0 && chunk->size <= kCameraChunkDataBytes && chunk->width > 0 &&
         chunk->width <= kMaxCameraWidth && chunk->height > 0 && chunk->height <= kMaxCameraHeight &&
         chunk->offset < image_bytes && static_cast<uint32_t>(chunk->size) <= image_bytes - chunk->offset;
}

/* ---- the handshake ---- */

void handshake_value(const char* label, const uint8_t* psk, int psk_size,
                     const uint8_t client_nonce[kNonceBytes], const uint8_t server_nonce[kNonceBytes],
                     const MacFunction& mac, uint8_t out[32]) {
  const uint8_t* pieces[3] = {reinterpret_cast<const uint8_t*>(label), client_nonce, server_nonce};
  const size_t sizes[3] = {strlen(label), kNonceBytes, kNonceBytes};
  mac.hmac(psk, static_cast<size_t>(psk_size), pieces, sizes, 3, out);
}

namespace {
int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}
}  // namespace

int parse_key_text(const char* text, uint8_t key[kMaxKeyBytes]) {
  int digits = 0;
  bool in_comment = false;
  for (const char* p = text; *p != '\0'; ++p) {
    if (*p == '\n') {
      in_comment = false;
      continue;
    }
    if (in_comment || *p == ' ' || *p == '\t' || *p == '\r') continue;
    if (*p == '#') {
      in_comment = true;
      continue;
    }
    const int v = hex_value(*p);
    if (v < 0 || digits == 2 * kMaxKeyBytes) return 0;
    if (digits % 2 == 0)
      key[digits / 2] = static_cast<uint8_t>(v << 4);
    else
      key[digits / 2] = static_cast<uint8_t>(key[digits / 2] | v);
    ++digits;
  }
  return digits % 2 == 0 && digits >= 32 ? digits / 2 : 0;
}

}  // namespace protocol
}  // namespace klopfdog
