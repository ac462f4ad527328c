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

// Hears every event as it is written to the log, in the log's own bytes: `klopfdog web`
// publishes them on LCM, so the live channels carry exactly what the log holds.
class LogMirror {
 public:
  virtual ~LogMirror() = default;
  virtual void written(const std::string& channel, const unsigned char* data, int size) noexcept = 0;
};

class SessionLog final : public ArenaWrapper {
 public:
  // Opens the log (throws std::runtime_error) and records everything `arena` does
  // (throws std::invalid_argument when the arena cannot be recorded). A non-empty
  // `about` (for a study's trial: its subject, set order, configuration, version and
  // seeds as key=value;...) is written first, on STUDY_TRIAL as the note of an
  // lcmt_trainer_command; the body never listens there. A `mirror` hears every event.
  SessionLog(const std::string& path, Arena& arena, const std::string& dog, const std::string& about = "",
             LogMirror* mirror = nullptr);
  ~SessionLog() override;

  void act(const TrainerAct& act) override;
  bool record(ChannelRecorder*) override { return false; }  // it is the recorder

  // A study mark (key=value;...) on STUDY_TRIAL, e.g. a trial's start or end (docs/study.md).
  void mark(const std::string& note);
  // The body's clock: utime of the last sensor update, the time marks carry.
  std::int64_t last_update_utime() const { return inner_.observation().utime; }
  // Closes the log and puts it at its path. Throws std::runtime_error, naming the log,
  // when any message could not be written.
  void finish();
  long long failed_writes() const;

 private:
  struct Parts;
  void trainer(int kind, const std::string& sensor);
  std::unique_ptr<Parts> parts_;
};

}  // namespace klopfdog::study
