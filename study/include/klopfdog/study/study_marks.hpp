// Study mode for people: the experimenter's marks of each trial's start and end,
// as `klopfdog teach --study` writes them on the STUDY_TRIAL channel of a session's
// LCM log, and the trial rows they make, so that `klopfdog study-report` gives a
// people's study the same CSV and report as a virtual one (docs/study.md).
//
//   event=start;subject=3;phase=finding_us;set=natural;action=forward;us=ball;config=natural.yaml;version=0.1.0
//   event=end;success=1
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "klopfdog/study/trial_table.hpp"

namespace klopfdog::study {

struct TrialStart {
  int subject = 0;
  std::string phase, set, action, us, config, version;
};

struct StudyMark {
  std::int64_t utime = 0;  // the body's clock when the mark was made
  std::string note;
};

std::string start_mark(const TrialStart& trial);
std::string end_mark(bool success);

// Pairs every start with the next end (a start without an end, or an end without a
// start, is left out) and numbers the trials per subject and phase; set_order lists
// each subject's training sets in the order they came. Throws TableError on a
// malformed mark.
std::vector<TrialRow> rows_from_marks(const std::vector<StudyMark>& marks);

}  // namespace klopfdog::study
