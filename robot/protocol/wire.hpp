/* klopfdog's wire protocol between the dog and the PC, version 1 (docs/protocol.md).
 *
 * A frame, little-endian:
 *   0  2  magic 'K' 'D'
 *   2  1  version (1)
 *   3  1  type (FrameType)
 *   4  2  payload length, at most kMaxPayloadBytes and exactly what the type needs
 *   6  2  flags, 0
 *   8  4  sequence number: 0 for handshake frames, 1, 2, ... per direction in a session
 *  12  n  payload
 *  12+n 16 MAC: HMAC-SHA-256(session key, direction || bytes 0..12+n), first 16 bytes;
 *          zero in handshake frames
 *  28+n 4  CRC-32 of bytes 0..28+n
 *
 * The codec is the same on both sides; only the HMAC differs (the robot's own
 * sha256.hpp, OpenSSL on the PC), behind MacFunction. C++98, no heap: encoders write
 * into the caller's buffer, decoders read from it. */
#ifndef KLOPFDOG_PROTOCOL_WIRE_HPP
#define KLOPFDOG_PROTOCOL_WIRE_HPP

#include <stddef.h>
#include <stdint.h>

#include "link.hpp"

namespace klopfdog {
namespace protocol {

enum {
  kVersion = 1,
  kHeaderBytes = 12,
  kMacBytes = 16,
  kCrcBytes = 4,
  kTrailerBytes = kMacBytes + kCrcBytes,
  kMaxPayloadBytes = 1200,
  kMaxFrameBytes = kHeaderBytes + kMaxPayloadBytes + kTrailerBytes,
  kNonceBytes = 16,
  kProofBytes = 32,
  kKeyBytes = 32,
  kMaxKeyBytes = 64,
  kCameraChunkDataBytes = 1024,
  kCameraChunkHeaderBytes = 16
};

enum FrameType {
  kHello = 0x01,     /* PC -> robot: client nonce, camera wishes */
  kChallenge = 0x02, /* robot -> PC: server nonce, the robot's proof */
  kResponse = 0x03,  /* PC -> robot: the PC's proof */
  kWelcome = 0x04,   /* robot -> PC: first authenticated frame; the settings in force */
  kCommand = 0x10,   /* PC -> robot */
  kHeartbeat = 0x11, /* PC -> robot: keeps the watchdog quiet; echoed as a pong */
  kSensor = 0x20,    /* robot -> PC, every 32 ms */
  kHealth = 0x21,
  kEvent = 0x22,
  kPong = 0x23,
  kCameraChunk = 0x24
};

/* Which way a frame goes: part of what the MAC covers, so a frame cannot be reflected back. */
enum Direction { kToPc = 'r', kToRobot = 'p' };

bool is_handshake(int type);
/* The payload length a type must have; for a camera chunk, its largest. -1: unknown type. */
int payload_bytes_of(int type);
bool direction_allows(int type, Direction direction);

/* HMAC-SHA-256 over the concatenation of `count` pieces. */
class MacFunction {
 public:
  virtual ~MacFunction() {}
  virtual void hmac(const uint8_t* key, size_t key_size, const uint8_t* const* pieces, const size_t* sizes,
                    int count, uint8_t out[32]) const = 0;
};

/* The robot's own HMAC (sha256.hpp). */
class BuiltinMac : public MacFunction {
 public:
  void hmac(const uint8_t* key, size_t key_size, const uint8_t* const* pieces, const size_t* sizes, int count,
            uint8_t out[32]) const;
};

struct FrameView {
  int type;
  uint32_t sequence;
  const uint8_t* payload;
  int payload_size;
  const uint8_t* frame; /* its first byte */
  int frame_size;
};

enum ParseResult {
  kParsed = 0,
  kNeedMore, /* a frame may still come: keep the bytes */
  kBadMagic,
  kBadVersion,
  kBadType,
  kBadLength, /* longer than the bound, or not what the type needs */
  kBadFlags,
  kBadCrc,
  kParseResultCount
};
const char* parse_result_name(ParseResult result);

/* Reads one frame at `in`: checks magic, version, type, length bound and CRC, not the MAC. */
ParseResult parse_frame(const uint8_t* in, int available, FrameView* view);

/* Where the next frame may start after a bad one at `in`: the next 'K' 'D', or `available`. */
int resync_offset(const uint8_t* in, int available);

/* Fills in header, MAC (session_key 0: zeros) and CRC around the payload already written
 * at out + kHeaderBytes; returns the frame's size. */
int seal_frame(uint8_t* out, int type, int payload_size, uint32_t sequence, Direction direction,
               const uint8_t* session_key, const MacFunction& mac);
bool mac_valid(const FrameView& view, Direction direction, const uint8_t session_key[kKeyBytes],
               const MacFunction& mac);

/* Accepts each sequence number once: higher than any seen, or one of the 64 below the
 * highest not yet seen (reordering on UDP). 0 is never a session frame. */
class ReplayWindow {
 public:
  ReplayWindow() : highest_(0), seen_below_(0) {}
  bool accept(uint32_t sequence);
  void reset() {
    highest_ = 0;
    seen_below_ = 0;
  }
  uint32_t highest() const { return highest_; }

 private:
  uint32_t highest_;
  uint64_t seen_below_; /* bit i: highest_ - 1 - i seen */
};

/* ---- payloads ---- */

struct Hello {
  uint8_t client_nonce[kNonceBytes];
  int camera_fps;   /* 0: no camera; at most 30 */
  int camera_scale; /* 1: 208 x 160, 2: 104 x 80, 4: 52 x 40 */
};
struct Challenge {
  uint8_t server_nonce[kNonceBytes];
  uint8_t robot_proof[kProofBytes];
};
struct Response {
  uint8_t pc_proof[kProofBytes];
};
struct Welcome {
  int camera_fps, camera_scale, camera_width, camera_height;
  int watchdog_ms;
};
struct Command {
  openr::LinkCommand command;
  uint32_t answers_frame; /* the robot frame number the PC's decision answers; 0 if none */
};
struct Heartbeat {
  uint64_t pc_time_us;
};
struct Pong {
  uint64_t pc_time_us;   /* the heartbeat's, echoed */
  uint32_t rejected;     /* frames the robot has rejected, all kinds */
  uint32_t roundtrip_us; /* the robot's last sensor-frame-to-command time; 0 if unknown */
};
struct Health {
  openr::HealthReport report;
  uint32_t rejected;
};
struct CameraChunk {
  uint32_t image_number, frame_number;
  int width, height;
  uint32_t offset; /* into the image's planes Y, Cr, Cb, back to back */
  const uint8_t* data;
  int size;
};

/* Encoders write the payload at `out` (a frame's payload area) and return its size. */
int encode_hello(const Hello& hello, uint8_t* out);
int encode_challenge(const Challenge& challenge, uint8_t* out);
int encode_response(const Response& response, uint8_t* out);
int encode_welcome(const Welcome& welcome, uint8_t* out);
int encode_command(const Command& command, uint8_t* out);
int encode_heartbeat(const Heartbeat& heartbeat, uint8_t* out);
int encode_pong(const Pong& pong, uint8_t* out);
int encode_sensor(const openr::LinkSensorFrame& frame, uint8_t* out);
int encode_health(const Health& health, uint8_t* out);
int encode_event(const actions::ActionEvent& event, uint8_t* out);
/* Writes the chunk's header and copies its data. */
int encode_camera_chunk(const CameraChunk& chunk, uint8_t* out);

/* Decoders check every field's range; false: the payload is not one of these. */
bool decode_hello(const FrameView& view, Hello* hello);
bool decode_challenge(const FrameView& view, Challenge* challenge);
bool decode_response(const FrameView& view, Response* response);
bool decode_welcome(const FrameView& view, Welcome* welcome);
bool decode_command(const FrameView& view, Command* command);
bool decode_heartbeat(const FrameView& view, Heartbeat* heartbeat);
bool decode_pong(const FrameView& view, Pong* pong);
bool decode_sensor(const FrameView& view, openr::LinkSensorFrame* frame);
bool decode_health(const FrameView& view, Health* health);
bool decode_event(const FrameView& view, actions::ActionEvent* event);
bool decode_camera_chunk(const FrameView& view, CameraChunk* chunk); /* data points into the frame */

/* ---- the handshake's keys ---- */

/* robot proof = HMAC(psk, "klopfdog robot" || client nonce || server nonce); the PC's
 * uses "klopfdog pc"; session key = HMAC(psk, "klopfdog session" || ...). */
void handshake_value(const char* label, const uint8_t* psk, int psk_size,
                     const uint8_t client_nonce[kNonceBytes], const uint8_t server_nonce[kNonceBytes],
                     const MacFunction& mac, uint8_t out[32]);
extern const char* const kRobotProofLabel;
extern const char* const kPcProofLabel;
extern const char* const kSessionKeyLabel;

/* A key file's text: 32..128 hex digits (16..64 bytes), blanks and '#' comments
 * ignored. Returns the key's size, or 0 when the text is not a key. */
int parse_key_text(const char* text, uint8_t key[kMaxKeyBytes]);

}  // namespace protocol
}  // namespace klopfdog

#endif
