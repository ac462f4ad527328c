// The brain on the channels, as `klopfdog brain` runs it: hears SENSOR_FRAME (and, for a
// study brain, BRAIN_SELECT), runs each update through the one BrainRunner with its
// messages going out on the transport, acks every update after the messages it caused
// (the body's lockstep waits for that ack, docs/channels.md), and sends a heartbeat
// every 100 ms of wall-clock time while idle. The brain's own time is the updates'
// utime only.
//
// Real-time rule: after construction, handling an update allocates nothing
// (test/bridge/test_bridge_no_allocation.cpp).
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <optional>

#include "klopfdog/bridge/brain_runner.hpp"
#include "klopfdog/bridge/channels.hpp"
#include "klopfdog/bridge/inbox.hpp"
#include "klopfdog/bridge/publisher.hpp"

namespace klopfdog::bridge {

inline constexpr std::chrono::milliseconds kIdleHeartbeat{100};

class BrainService {
 public:
  struct Hooks {
    // After each update has been handled and acked (e.g. to save the weights); may be empty.
    std::function<void(const BrainNode& brain, const lcmt_sensor_frame& update)> updated;
    // After a study brain answered a set request; may be empty.
    std::function<void(const lcmt_brain_select& request, const lcmt_brain_installed& answer)> selected;
  };

  BrainService(Transport& transport, const Channels& channels, const core::BrainConfig& config,
               Hooks hooks = {});
  BrainService(Transport& transport, const Channels& channels, const core::StudySets& sets, Hooks hooks = {});

  // Handles what arrives within timeout_ms, and the idle heartbeat when it is due.
  // Returns false when the transport failed.
  bool handle(int timeout_ms) noexcept;
  // Publishes the heartbeat now, with the counters of every channel heard.
  void heartbeat(std::int8_t state) noexcept;

  BrainRunner& runner() noexcept { return runner_; }
  InboxCounters counters() const noexcept;
  const Transport& transport() const noexcept { return transport_; }

 private:
  // Both public constructors: `brain` is a BrainConfig or StudySets.
  template <class Brain>
  BrainService(Transport& transport, const Channels& channels, Hooks hooks, const Brain& brain);
  void subscribe();
  void on_update(const lcmt_sensor_frame& update) noexcept;
  void on_select(const lcmt_brain_select& request) noexcept;

  Transport& transport_;
  const Channels& channels_;
  Hooks hooks_;
  Publisher publisher_;
  LcmBrainSink sink_;
  BrainRunner runner_;
  const char* problem_ = "";  // the last problem heard, for the heartbeat's text
  std::chrono::steady_clock::time_point last_heartbeat_;
  std::optional<Inbox<lcmt_sensor_frame>> updates_;
  std::optional<Inbox<lcmt_brain_select>> selects_;
};

}  // namespace klopfdog::bridge
