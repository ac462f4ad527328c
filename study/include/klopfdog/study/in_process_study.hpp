// The experimenter (experimenter.hpp) on a simulated dog in the same process: its
// requests are answered at once by installing the variant of the study sets in the
// session's brain and log, as a study brain (`klopfdog brain --study-sets`) answers
// them over LCM. `klopfdog teach --study` and `klopfdog web` run their studies on it.
#pragma once

#include <string>
#include <vector>

#include "klopfdog/core/study_sets.hpp"
#include "klopfdog/study/experimenter.hpp"
#include "klopfdog/study/session_log.hpp"

namespace klopfdog::study {

class InProcessStudy final : public ExperimenterOutput {
 public:
  // Reads the study sets (throws with the file's reason) and installs the natural set.
  InProcessStudy(SessionLog& log, int subject, const std::string& study_sets_path, std::string version);

  // The experimenter's keys (experimenter.hpp); only capitals: the small letters are the dog's.
  bool key(int key);
  // Each sensor update: a finding trial ends on its behaviour.
  void watch(const Observation& now);
  bool trial_running() const { return experimenter_.trial_running(); }
  int trials_done() const { return experimenter_.trials_done(); }
  std::string status() const;
  const std::string& last_said() const { return said_; }
  // The US of `set`'s `action` alone (finding) or of its training brain ("": training).
  std::string us_of(const std::string& set, const std::string& action) const;

  void select(const lcmt_brain_select& request) override;
  void mark(std::int64_t utime, const std::string& note) override;
  void say(const std::string& line) override { said_ = line; }

 private:
  const core::StudyVariant* find(const std::string& set, bool finding, const std::string& action) const;

  SessionLog& log_;
  std::vector<core::StudyVariant> variants_;
  Experimenter experimenter_;
  std::string said_;
};

}  // namespace klopfdog::study
