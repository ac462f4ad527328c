// Records a trial as an LCM log, the same messages on the same channels as the body
// and brain processes publish (docs/channels.md): every sensor update, the trainer's
// commands, the brain's commands, stimulus events and states (as the arena's one brain
// runner made them) and the experimenter's marks. `klopfdog brain --replay LOG --check`
// therefore reproduces the log, `klopfdog plot-brain --log LOG` draws it and
// `klopfdog study-report` reads its marks.
//
// The log is written to PATH.partial and renamed to PATH by finish(), so a log at PATH
// is always whole; a session that ends early leaves what it had in PATH.partial.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "klopfdog/study/arena.hpp"

namespace klopfdog::study {

class SessionLog final : public Arena {
 public:
  // Opens the log (throws std::runtime_error) and records everything `arena` does
  // (throws std::invalid_argument when the arena cannot be recorded). A non-empty
  // `about` (for a study's trial: its subject, set order, configuration, version and
  // seeds as key=value;...) is written first, on STUDY_TRIAL as the note of an
  // lcmt_trainer_command; the body never listens there.
  SessionLog(const std::string& path, Arena& arena, const std::string& dog, const std::string& about = "");
  ~SessionLog() override;

  void press(hal::TouchSensor touch) override;
  void release(hal::TouchSensor touch) override;
  void hold_hand_at_chest() override;
  void remove_hand() override;
  void show_ball(const BallPlacement& placement) override;
  void hide_ball() override;
  const Observation& advance() override { return arena_.advance(); }
  const Observation& observation() const override { return arena_.observation(); }
  const std::vector<std::string>& brain_inputs() const override { return arena_.brain_inputs(); }
  const std::vector<std::string>& brain_actions() const override { return arena_.brain_actions(); }
  double activity(int n) const override { return arena_.activity(n); }
  double net_weight(int n, int i) const override { return arena_.net_weight(n, i); }
  double brain_input(int i) const override { return arena_.brain_input(i); }
  void install_brain(const core::BrainConfig& brain) override { arena_.install_brain(brain); }
  bool record(ChannelRecorder*) override { return false; }  // it is the recorder

  // A study mark (key=value;...) on STUDY_TRIAL, e.g. a trial's start or end (docs/study.md).
  void mark(const std::string& note);
  // The body's clock: utime of the last sensor update, the time marks carry.
  std::int64_t last_update_utime() const { return arena_.observation().utime; }
  // Closes the log and puts it at its path. Throws std::runtime_error, naming the log,
  // when any message could not be written.
  void finish();
  long long failed_writes() const;

 private:
  struct Parts;
  void trainer(int kind, const std::string& sensor);
  Arena& arena_;
  std::unique_ptr<Parts> parts_;
};

}  // namespace klopfdog::study
