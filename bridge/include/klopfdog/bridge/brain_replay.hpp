// Replays an lcm-logger log into a fresh brain: every message on the sensor-frame
// channel goes through the same validation and the same BrainNode as live, so the
// action commands and brain states come out as the live brain published them, bit
// for bit.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

#include "klopfdog/bridge/channels.hpp"
#include "klopfdog/core/brain_config.hpp"
#include "klopfdog/core/study_sets.hpp"

namespace klopfdog::bridge {

class ReplayError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

using EncodedMessages = std::vector<std::vector<std::uint8_t>>;

struct ReplayResult {
  long long frames = 0;               // messages on the sensor-frame channel (dropped ones included)
  long long frames_dropped = 0;       // of those, refused by validation, as live
  EncodedMessages replayed_states;    // encoded brain states of the fresh brain, in order
  EncodedMessages recorded_states;    // brain-state messages found in the log, in order
  EncodedMessages replayed_commands;  // encoded action commands of the fresh brain, in order
  EncodedMessages recorded_commands;  // action-command messages found in the log, in order
};

// Throws ReplayError when the log cannot be read. `weights_path` (may be empty) is
// loaded into the fresh brain first, as `klopfdog brain --weights` would. With
// `trace`, writes the core's CSV trace (core::write_trace_row) of every step.
ReplayResult replay_log(const std::string& log_path, const core::BrainConfig& config,
                        const Channels& channels, const std::string& weights_path, std::ostream* trace);

// A study session's log into a fresh study brain (`klopfdog brain --study-sets`):
// the brain installs each set where the live one did, after the frame each
// accepted BRAIN_INSTALLED names. The replay starts at the first of them (the
// brain's announcement when the log began before the brain), so only the brain
// states and action commands of later frames are kept from the log. Throws
// ReplayError when the log cannot be read or holds no accepted install.
ReplayResult replay_study_log(const std::string& log_path, const core::StudySets& sets,
                              const Channels& channels);

// "" when the replay reproduced the log: the log holds sensor frames and brain
// states, and every brain state and every action command of the replay equals the
// log's, byte for byte and in order. Otherwise what is missing, or which message
// first differs.
std::string check_replay(const ReplayResult& result, const Channels& channels);

}  // namespace klopfdog::bridge
