// The receiving end of one channel: decodes raw bytes into one preallocated
// message, validates it and hands it on. A message that is oversized, truncated,
// of the wrong type or invalid is counted, logged (rate-limited) and dropped; it
// never reaches the handler and never throws out of here.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <functional>
#include <new>
#include <string>

#include "klopfdog/bridge/rate_limited_log.hpp"
#include "klopfdog/bridge/transport.hpp"
#include "klopfdog/bridge/validate.hpp"
#include "klopfdog/bridge/wire_check.hpp"

namespace klopfdog::bridge {

struct InboxCounters {
  long long received = 0;
  long long accepted = 0;
  long long oversized = 0;   // bigger than MaxBytes, or bytes left over after decoding
  long long truncated = 0;   // ran out of bytes while decoding
  long long wrong_type = 0;  // another type's fingerprint (or too short to hold one)
  long long invalid = 0;     // decoded, but validate() refused it

  long long malformed() const noexcept { return oversized + truncated + wrong_type; }
  InboxCounters& operator+=(const InboxCounters& other) noexcept {
    received += other.received;
    accepted += other.accepted;
    oversized += other.oversized;
    truncated += other.truncated;
    wrong_type += other.wrong_type;
    invalid += other.invalid;
    return *this;
  }
  long long dropped() const noexcept { return malformed() + invalid; }
};

enum class Verdict { kAccepted, kOversized, kTruncated, kWrongType, kInvalid };

// Decodes `size` bytes into `message` and checks it with `check` (a message's own
// validate unless told otherwise). Never throws; on a refusal `problem` names why.
template <class Message, class Check>
Verdict decode_checked(const void* data, std::size_t size, Message& message, const char*& problem,
                       Check check) noexcept {
  problem = nullptr;
  if (size > MaxBytes<Message>::value) {
    problem = "oversized";
    return Verdict::kOversized;
  }
  std::int64_t fingerprint = 0;
  const bool has_fingerprint = size >= sizeof fingerprint &&
                               __int64_t_decode_array(data, 0, static_cast<int>(size), &fingerprint, 1) == 8;
  if (!has_fingerprint || fingerprint != Message::getHash()) {
    problem = "wrong type (fingerprint)";
    return Verdict::kWrongType;
  }
  switch (wire_shape<Message>(data, size)) {
    case WireShape::kFits: break;
    case WireShape::kCorrupt: problem = "truncated or corrupt"; return Verdict::kTruncated;
    case WireShape::kOverCapacity: problem = "array longer than any brain has"; return Verdict::kInvalid;
  }
  int used = -1;
  try {
    used = message.decode(data, 0, static_cast<int>(size));
  } catch (const std::bad_alloc&) {  // every length is checked; only memory can run out, by a bounded amount
    used = -1;
  }
  if (used < 0) {
    problem = "truncated or corrupt";
    return Verdict::kTruncated;
  }
  if (static_cast<std::size_t>(used) != size) {
    problem = "bytes left over (oversized)";
    return Verdict::kOversized;
  }
  problem = check(message);
  return problem ? Verdict::kInvalid : Verdict::kAccepted;
}

template <class Message>
Verdict decode_checked(const void* data, std::size_t size, Message& message, const char*& problem) noexcept {
  return decode_checked(data, size, message, problem, [](const Message& m) noexcept { return validate(m); });
}

// A recorded message (an LCM log's event) decoded and validated as a live one would be:
// a hostile message in a log is refused here, never handed to LCM's decode unchecked.
template <class Message>
bool decode_recorded(const void* data, std::int32_t size, Message& message) noexcept {
  const char* problem = nullptr;
  return size >= 0 &&
         decode_checked(data, static_cast<std::size_t>(size), message, problem) == Verdict::kAccepted;
}

template <class Message>
class Inbox {
 public:
  using Handler = std::function<void(const Message&)>;           // must not throw
  using DropHandler = std::function<void(const char* problem)>;  // must not throw

  // Subscribes to exactly `channel` on `transport` (when given; nullptr makes an
  // inbox fed by hand through accept(), e.g. from a log). `on_drop`, when given,
  // hears of every dropped message after it has been counted.
  Inbox(Transport* transport, std::string channel, Handler handler, DropHandler on_drop = {},
        const char* who = "klopfdog")
      : channel_(std::move(channel)), handler_(std::move(handler)), on_drop_(std::move(on_drop)), log_(who) {
    prepare(message_);
    if (transport) subscription_ = transport->subscribe(channel_, &Inbox::on_raw, this);
    transport_ = transport;
  }
  ~Inbox() {
    if (transport_) transport_->unsubscribe(subscription_);
  }
  Inbox(const Inbox&) = delete;
  Inbox& operator=(const Inbox&) = delete;

  // Decodes, validates and hands on one message's bytes. Returns true when accepted.
  bool accept(const void* data, std::size_t size) noexcept {
    ++counters_.received;
    const char* problem = nullptr;
    switch (decode_checked(data, size, message_, problem)) {
      case Verdict::kAccepted:
        ++counters_.accepted;
        handler_(message_);
        return true;
      case Verdict::kOversized: ++counters_.oversized; break;
      case Verdict::kTruncated: ++counters_.truncated; break;
      case Verdict::kWrongType: ++counters_.wrong_type; break;
      case Verdict::kInvalid: ++counters_.invalid; break;
    }
    log_.report(channel_.c_str(), problem);
    if (on_drop_) on_drop_(problem);
    return false;
  }

  const InboxCounters& counters() const noexcept { return counters_; }
  const std::string& channel() const noexcept { return channel_; }

 private:
  static void on_raw(const void* data, std::size_t size, void* self) {
    static_cast<Inbox*>(self)->accept(data, size);
  }

  std::string channel_;
  Handler handler_;
  DropHandler on_drop_;
  RateLimitedLog log_;
  Message message_;
  InboxCounters counters_;
  Transport* transport_ = nullptr;
  Transport::Subscription* subscription_ = nullptr;
};

}  // namespace klopfdog::bridge
