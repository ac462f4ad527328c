// libFuzzer: the receiving path of every LCM message type (bridge::decode_checked:
// the length walk, LCM's generated decode, validate) on arbitrary bytes.
//
// Input: one byte that picks the type (low nibble, modulo the 11 types; with bit 7
// set the type's fingerprint is written over the first 8 bytes of the rest, so that
// most inputs get past the type check), then the message's bytes. Beyond "no crash,
// no undefined behaviour, no leak", every input is checked against what the inbox
// promises: a walk that finds every length in place means LCM's decode reads exactly
// the walked bytes without throwing, and an accepted message is valid and encodes
// back to the bytes it came in.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "klopfdog/bridge/inbox.hpp"

namespace {

using namespace klopfdog;

[[noreturn]] void broken(const char* type, const char* promise) {
  std::fprintf(stderr, "%s: %s\n", type, promise);
  std::abort();
}

template <class Message>
void check(const std::uint8_t* data, std::size_t size) {
  // One message per type for the whole run, as an inbox keeps one: what a bad
  // message leaves behind meets every later one.
  static Message* kept = [] {
    static Message message;
    bridge::prepare(message);
    return &message;
  }();
  const char* type = Message::getTypeName();
  const char* problem = nullptr;
  const auto verdict = bridge::decode_checked(data, size, *kept, problem);
  if ((verdict == bridge::Verdict::kAccepted) != (problem == nullptr))
    broken(type, "a verdict without its reason");

  std::int64_t fingerprint = 0;
  const bool right_type = size >= 8 && __int64_t_decode_array(data, 0, 8, &fingerprint, 1) == 8 &&
                          fingerprint == Message::getHash();
  std::size_t walked = 0;
  if (right_type && size <= bridge::MaxBytes<Message>::value &&
      bridge::wire_shape<Message>(data, size, &walked) == bridge::WireShape::kFits) {
    Message fresh;
    int used = -1;
    try {
      used = fresh.decode(data, 0, static_cast<int>(size));
    } catch (...) {
      broken(type, "LCM's decode threw on a message whose lengths the walk found in place");
    }
    if (used < 0 || static_cast<std::size_t>(used) != walked)
      broken(type, "the walk and LCM's decode disagree");
  }
  if (verdict != bridge::Verdict::kAccepted) return;
  if (bridge::validate(*kept) != nullptr) broken(type, "accepted, yet not valid");
  std::vector<std::uint8_t> again(size + 1);
  const int length = kept->encode(again.data(), 0, static_cast<int>(again.size()));
  if (length != static_cast<int>(size) || std::memcmp(again.data(), data, size) != 0)
    broken(type, "accepted, yet it encodes to other bytes");
}

using Check = void (*)(const std::uint8_t*, std::size_t);
struct Type {
  Check check;
  std::int64_t (*fingerprint)();
};

template <class Message>
constexpr Type type() {
  return {&check<Message>, &Message::getHash};
}

constexpr Type kTypes[] = {
    type<lcmt_sensor_sample>(),   type<lcmt_sensor_frame>(),    type<lcmt_action_command>(),
    type<lcmt_action_event>(),    type<lcmt_stimulus_event>(),  type<lcmt_brain_state>(),
    type<lcmt_trainer_command>(), type<lcmt_heartbeat>(),       type<lcmt_link_health>(),
    type<lcmt_brain_select>(),    type<lcmt_brain_installed>(), type<lcmt_camera_image>(),
};
constexpr std::size_t kTypeCount = sizeof kTypes / sizeof kTypes[0];

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const Type& picked = kTypes[(data[0] & 0x0F) % kTypeCount];
  std::vector<std::uint8_t> message(data + 1, data + size);
  if ((data[0] & 0x80) && message.size() >= 8) {
    const std::int64_t hash = picked.fingerprint();
    __int64_t_encode_array(message.data(), 0, 8, &hash, 1);
  }
  picked.check(message.data(), message.size());
  return 0;
}
