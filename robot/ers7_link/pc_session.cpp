#include "pc_session.hpp"

#include <openssl/crypto.h>

#include "openssl_mac.hpp"

namespace klopfdog::ers7_link {

using namespace protocol;

PcSession::PcSession(std::span<const std::uint8_t> psk, const MacFunction& mac)
    : psk_(psk.begin(), psk.end()), mac_(mac) {}

int PcSession::hello(Frame& out, int camera_fps, int camera_scale) {
  Hello h{};
  random_bytes(client_nonce_);
  std::copy(client_nonce_.begin(), client_nonce_.end(), h.client_nonce);
  h.camera_fps = camera_fps;
  h.camera_scale = camera_scale;
  challenged_ = keyed_ = up_ = false;
  send_sequence_ = 0;
  replay_.reset();
  return seal_frame(out.data(), kHello, encode_hello(h, out.data() + kHeaderBytes), 0, kToRobot, nullptr,
                    mac_);
}

int PcSession::answer_challenge(const FrameView& view, Frame& out) {
  Challenge challenge;
  if (challenged_ || view.sequence != 0 || !decode_challenge(view, &challenge)) return 0;
  std::copy(challenge.server_nonce, challenge.server_nonce + kNonceBytes, server_nonce_.begin());
  const int psk_size = static_cast<int>(psk_.size());
  std::uint8_t expected[kProofBytes];
  handshake_value(kRobotProofLabel, psk_.data(), psk_size, client_nonce_.data(), server_nonce_.data(), mac_,
                  expected);
  // Only a robot that holds the key can answer our nonce: anyone else is not our dog.
  if (CRYPTO_memcmp(expected, challenge.robot_proof, kProofBytes) != 0) return 0;
  challenged_ = true;
  Response response;
  handshake_value(kPcProofLabel, psk_.data(), psk_size, client_nonce_.data(), server_nonce_.data(), mac_,
                  response.pc_proof);
  handshake_value(kSessionKeyLabel, psk_.data(), psk_size, client_nonce_.data(), server_nonce_.data(), mac_,
                  session_key_.data());
  keyed_ = true;
  return seal_frame(out.data(), kResponse, encode_response(response, out.data() + kHeaderBytes), 0, kToRobot,
                    nullptr, mac_);
}

bool PcSession::accept_welcome(const FrameView& view, Welcome& welcome) {
  if (!keyed_ || up_ || view.type != kWelcome) return false;
  if (open(view) != Verdict::kAccepted || !decode_welcome(view, &welcome)) return false;
  up_ = true;
  return true;
}

int PcSession::seal(int type, int payload_size, Frame& out) {
  return seal_frame(out.data(), type, payload_size, ++send_sequence_, kToRobot, session_key_.data(), mac_);
}

int PcSession::seal_command(const Command& command, Frame& out) {
  return seal(kCommand, encode_command(command, out.data() + kHeaderBytes), out);
}

int PcSession::seal_heartbeat(const Heartbeat& heartbeat, Frame& out) {
  return seal(kHeartbeat, encode_heartbeat(heartbeat, out.data() + kHeaderBytes), out);
}

Verdict PcSession::open(const FrameView& view) {
  if (!keyed_ || !direction_allows(view.type, kToPc) || is_handshake(view.type))
    return Verdict::kUnauthenticated;
  if (!mac_valid(view, kToPc, session_key_.data(), mac_)) return Verdict::kUnauthenticated;
  return replay_.accept(view.sequence) ? Verdict::kAccepted : Verdict::kReplayed;
}

}  // namespace klopfdog::ers7_link
