/* Carries the link mailbox over one TCP endpoint of the ANT stack with klopfdog's
 * authenticated wire protocol (wire.hpp, docs/protocol.md). One PC at a time: listen,
 * answer the handshake (HMAC-SHA-256 challenge-response on the pre-shared key), then
 * trade MAC'd frames until the connection drops, then listen again. Every frame that
 * fails a check is dropped and counted by reason; none ends the connection except a
 * wrong proof in the handshake.
 *
 * Each 32 ms pump() sends the sensor frame, health, action events, pongs and then, in a
 * send of their own, within a fixed byte budget, the next chunks of the camera image
 * (downscaled as configured), so the link never asks for more than about 2 Mbit/s. Buffers come from the
 * stack at start(); nothing is allocated after. C++98. */
#ifndef KLOPFDOG_ROBOT_OPENR_ANT_LINK_HPP
#define KLOPFDOG_ROBOT_OPENR_ANT_LINK_HPP

#include <EndpointTypes.h>
#include <TCPEndpointMsg.h>
#include <ant.h>

#include "link.hpp"
#include "link_config.hpp"
#include "nonce.hpp"
#include "wire.hpp"

namespace klopfdog {
namespace openr {

/* Microseconds on some steady clock, wrapping; for the round-trip figures only. */
class LinkClock {
 public:
  virtual ~LinkClock() {}
  virtual uint32_t now_us() const = 0;
};

enum RejectReason {
  kRejectMalformed = 0, /* bad magic, version, type, length, flags: resynchronised */
  kRejectCrc,
  kRejectUnauthenticated, /* bad MAC, data before the handshake, wrong direction, wrong proof */
  kRejectReplayed,
  kRejectInvalid, /* authenticated but a field out of range */
  kRejectReasonCount
};

struct RoundTripStats {
  enum { kBuckets = 1024, kBucketUs = 100 }; /* 0.1 ms each; the last also holds everything longer */
  long count;
  uint32_t last_us, min_us, max_us;
  long histogram[kBuckets];
};

class AntLink {
 public:
  struct Entries {
    Selector listen, receive, send, close;
  };
  enum {
    kSendBytes = 8192,
    kReceiveBytes = 2 * protocol::kMaxFrameBytes,
    kCameraBytesPerPump = 7 * (protocol::kCameraChunkDataBytes + 36), /* 7 chunks: about 1.8 Mbit/s */
    kMaxImageBytes = 3 * ers7::kCameraWidth * ers7::kCameraHeight,
    kSendTimes = 32
  };

  explicit AntLink(LinkMailbox& mailbox);

  bool start(OID& self, const Entries& entries, Port port, const LinkConfig& config);
  void stop();
  /* Each 32 ms: sends what the mailbox holds for the PC once a session is up. */
  void pump();
  void set_clock(const LinkClock* clock) { clock_ = clock; }

  bool connected() const { return connected_; }
  bool authenticated() const { return state_ == kEstablished; }
  /* True once after a session ended (the PC went away): the watchdog need not wait. */
  bool take_session_lost();
  long rejected(RejectReason reason) const { return rejected_[reason]; }
  long rejected_total() const;
  long sessions() const { return sessions_; }
  long camera_images_sent() const { return images_sent_; }
  long bytes_sent() const { return bytes_sent_; }
  const RoundTripStats& round_trips() const { return round_trips_; }

  void on_listen(ANTENVMSG msg);
  void on_receive(ANTENVMSG msg);
  void on_send(ANTENVMSG msg);
  void on_close(ANTENVMSG msg);

 private:
  enum SessionState { kAwaitHello, kAwaitResponse, kEstablished };
  struct SentFrame {
    uint32_t frame_number, time_us;
  };
  /* When the object handed over its posted-th sensor frame (one per pump). */
  struct PumpTime {
    long posted;
    uint32_t time_us;
  };

  void listen();
  void receive();
  void close();
  void end_session();
  int take_frames(int available);
  void handle(const protocol::FrameView& view);
  void handle_hello(const protocol::FrameView& view);
  void handle_response(const protocol::FrameView& view);
  void handle_session_frame(const protocol::FrameView& view);
  void note_round_trip(uint32_t answers_frame);
  void reject(RejectReason reason) { ++rejected_[reason]; }
  void flush(bool camera = true);
  int append(int at, int type, int payload_size);
  int append_handshake(int at);
  int append_session_frames(int at);
  int append_camera(int at);
  void snapshot_camera();
  void stir(const LinkSensorFrame& frame);

  LinkMailbox* mailbox_;
  OID self_;
  Entries entries_;
  antStackRef stack_;
  antModuleRef endpoint_;
  byte* send_buffer_;
  byte* receive_buffer_;
  int carried_; /* bytes of a partial frame kept from the last receive */
  Port port_;
  bool started_;
  bool connected_;
  bool sending_;
  bool closing_;
  bool camera_due_; /* the pump's camera chunks wait for its sensor frame's send */
  bool session_lost_;

  LinkConfig config_;
  protocol::BuiltinMac mac_;
  protocol::NonceSource nonces_;
  SessionState state_;
  protocol::Hello hello_;
  protocol::Challenge challenge_;
  uint8_t session_key_[protocol::kKeyBytes];
  protocol::ReplayWindow replay_;
  uint32_t send_sequence_;
  bool challenge_pending_;
  bool welcome_pending_;
  bool pong_pending_;
  protocol::Pong pong_;
  long rejected_[kRejectReasonCount];
  long sessions_;
  long bytes_sent_;

  int camera_fps_, camera_scale_;
  uint8_t image_[kMaxImageBytes];
  int image_width_, image_height_, image_bytes_, image_sent_;
  uint32_t image_number_, image_frame_;
  long layers_seen_;
  long camera_credit_; /* ms x fps: an image is due at 1000 */
  long images_sent_;

  const LinkClock* clock_;
  SentFrame sent_[kSendTimes];
  PumpTime pump_times_[kSendTimes];
  RoundTripStats round_trips_;
};

}  // namespace openr
}  // namespace klopfdog

#endif
