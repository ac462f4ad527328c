// A running simulated body and helpers to drive it for a while.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "klopfdog/robot/stimuli.hpp"
#include "klopfdog/sim/sim_body.hpp"

namespace klopfdog::test {

struct RunningBody {
  explicit RunningBody(sim::SimBodyConfig config = {}) : body(config), deriver(config.calibration) {
    must(body.configure());
    must(body.start());
  }
  // A fixture cannot ASSERT: a transition that did not succeed fails the test by throwing.
  static void must(const hal::Result& result) {
    if (!result.ok())
      throw std::runtime_error(std::string(hal::result_code_name(result.code)) + ": " + result.reason);
  }
  // Reads frames for `seconds` of simulated time, deriving stimuli and keeping events.
  static int updates_in_s(double seconds) {
    return static_cast<int>(seconds * 1000.0 / ers7::kSensorUpdateMs + 0.5);
  }
  void run_s(double seconds, actions::Action command = actions::kNone) {
    const int frames = updates_in_s(seconds);
    for (int i = 0; i < frames; ++i) {
      if (command != actions::kNone) body.command(command);
      if (body.read_update(frame)) ++updates_read;
      stimuli = deriver.derive(frame);
      for (int s = 0; s < hal::kStimulusCount; ++s) {
        if (stimuli[static_cast<std::size_t>(s)] > 0) ever_on[static_cast<std::size_t>(s)] = true;
      }
      actions::ActionEvent event;
      while (body.poll_event(event)) events.push_back(event);
    }
  }
  double stimulus(hal::Stimulus s) const { return stimuli[static_cast<std::size_t>(s)]; }
  bool was_ever_on(hal::Stimulus s) const { return ever_on[static_cast<std::size_t>(s)]; }
  void forget() {
    ever_on = {};
    events.clear();
  }
  int count(actions::EventKind kind, actions::Action action) const {
    int n = 0;
    for (const auto& e : events) n += e.kind == kind && e.action == action;
    return n;
  }

  sim::SimBody body;
  hal::StimulusDeriver deriver;
  hal::SensorUpdate frame;
  long updates_read = 0;  // read_update() calls that gave an update
  hal::Stimuli stimuli{};
  std::array<bool, hal::kStimulusCount> ever_on{};
  std::vector<actions::ActionEvent> events;
};

}  // namespace klopfdog::test
