// Records a session in the simulator as an LCM log, the same messages on the same
// channels as the body and brain processes publish (docs/channels.md): every
// sensor frame, the trainer's commands, and the brain's commands, stimulus events
// and states, computed by bridge::BrainNode exactly as `klopfdog brain` computes
// them. `klopfdog brain --replay LOG --check` therefore reproduces the log, and
// `klopfdog plot-brain --log LOG` draws it.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "klopfdog/core/brain_config.hpp"
#include "klopfdog/study/sim_arena.hpp"

namespace klopfdog::study {

class SessionLog final : public Arena {
 public:
  // Opens `path` for writing (throws std::runtime_error) and wraps `arena`. A
  // non-empty `about` (for a study's trial: its subject, set order, configuration,
  // version and seeds as key=value;...) is written first, on channel STUDY_TRIAL as
  // the note of an lcmt_trainer_command; the body never listens there.
  SessionLog(const std::string& path, SimArena& arena, const core::BrainConfig& brain, const std::string& dog,
             const std::string& about = "");
  ~SessionLog() override;

  void press(Touch touch) override;
  void release(Touch touch) override;
  void hold_hand_at_chest() override;
  void remove_hand() override;
  void show_ball(const BallPlacement& placement) override;
  void hide_ball() override;
  const Observation& advance() override;
  const Observation& observation() const override { return arena_.observation(); }
  const std::vector<std::string>& brain_inputs() const override { return arena_.brain_inputs(); }
  const std::vector<std::string>& brain_actions() const override { return arena_.brain_actions(); }
  double activity(int n) const override { return arena_.activity(n); }
  double net_weight(int n, int i) const override { return arena_.net_weight(n, i); }
  double brain_input(int i) const override { return arena_.brain_input(i); }

  // Brain steps where the logged brain chose differently from the arena's: 0 unless
  // the two brains diverged (they run the same code on the same frames).
  long long disagreements() const;
  // Swaps the behaviour set: the arena and the logged brain both start afresh with `brain`.
  void install_brain(const core::BrainConfig& brain);
  // A study mark (key=value;...) on STUDY_TRIAL, e.g. a trial's start or end (docs/study.md).
  void mark(const std::string& note);
  // The body's clock: utime of the last sensor frame logged, the time marks carry.
  std::int64_t last_frame_utime() const;

 private:
  struct Parts;
  void trainer(int kind, const std::string& sensor);
  SimArena& arena_;
  std::string study_channel_;
  std::unique_ptr<Parts> parts_;
};

}  // namespace klopfdog::study
