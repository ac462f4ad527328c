// A study: N virtual subjects, each going through the paper's two phases
// (section 6.1), every trial one row. Subject i's seed derives from the study
// seed and i alone, so any share of the subjects (a shard) gives exactly the rows
// a single run gives for them.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "klopfdog/study/arena.hpp"
#include "klopfdog/study/judge.hpp"
#include "klopfdog/study/subject.hpp"
#include "klopfdog/study/trial_table.hpp"

namespace klopfdog::study {

enum class SetChoice { kNatural, kUnnatural, kBoth };
const char* set_choice_name(SetChoice sets);
bool parse_set_choice(const std::string& text, SetChoice& sets);

struct StudyConfig {
  std::uint64_t seed = 1;
  int subjects = 4;
  SetChoice sets = SetChoice::kBoth;
  std::string config_dir;  // holds natural.yaml, natural-training.yaml, unnatural.yaml
  SubjectParameters parameters;
  TaskThresholds thresholds;
  bool finding = true;      // run the finding-US phase
  bool training = true;     // run the classical-conditioning phase
  std::string version;      // klopfdog's version, recorded in every row
  std::string trace_dir;    // when set, every trial's brain trace goes there as CSV (docs/study.md)
  std::string lcm_log_dir;  // when set, every trial is recorded there as an LCM log (study::SessionLog)
  ArenaFactory arena;       // required
};

// The order subject `index` trains the sets in: counterbalanced, natural first for
// even indices.
std::vector<std::string> set_order(const StudyConfig& config, int index);
std::uint64_t subject_seed(const StudyConfig& config, int index);

// Reads the three behaviour-set files before any subject runs; throws
// core::ConfigError naming the file and the problem.
void check_configs(const StudyConfig& config);

// Both phases for one subject; the rows in the order they happened.
std::vector<TrialRow> run_subject(const StudyConfig& config, int index);

// The subjects of shard k of n (1-based): indices i with i % n == k - 1.
std::vector<int> shard_subjects(int subjects, int shard, int shards);

// What a run says as each subject finishes: its index and its rows, in the order
// they happened.
using SubjectDone = std::function<void(int index, const std::vector<TrialRow>& rows)>;

// Runs the subjects in `workers` processes (fork), each with its own simulator. Each
// worker is given one subject at a time, the next one as it finishes the last, so no
// worker idles while subjects are left. `on_subject` is called in this process as
// subjects finish, in the order they finish; a subject's rows depend only on the
// study and its index, never on the worker. Throws std::runtime_error when a worker
// fails (the subjects reported before stay reported).
void run_each_subject(const StudyConfig& config, const std::vector<int>& subjects, int workers,
                      const SubjectDone& on_subject);

// The same, collecting the rows: sorted by subject and trial, whatever order the
// workers finished in. `progress(done, total)` is called as subjects finish.
std::vector<TrialRow> run_subjects(const StudyConfig& config, const std::vector<int>& subjects, int workers,
                                   const std::function<void(int, int)>& progress);

// The progress file of a run, DIR/trials.csv.partial (docs/study.md, "Resuming a study"):
// a first line naming everything the rows depend on, then each finished subject's
// rows as trial CSV lines followed by "done INDEX ROWS". Written with write(2) as
// each subject finishes, so after a kill the file is valid up to its last complete
// "done" line; anything after it (a subject half written) is ignored and redone.
std::string journal_header(const StudyConfig& config, const std::string& shard);

struct JournalContents {
  bool found = false;           // the file exists and has a complete first line
  std::vector<TrialRow> rows;   // of the finished subjects, in the file's order
  std::vector<int> done;        // the finished subjects, in the file's order
  std::size_t valid_bytes = 0;  // the length of the valid part (from the start)
};

// Reads a progress file. Throws JournalMismatch, naming the file and the options that
// differ, when its first line is not `header`.
class JournalMismatch : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
JournalContents read_journal(const std::string& path, const std::string& header);

class JournalWriter {
 public:
  // Starts the file afresh with `header` (replacing any), or, given what read_journal
  // found, cuts it to its valid part and carries on after it.
  JournalWriter(const std::string& path, const std::string& header, const JournalContents& kept = {});
  ~JournalWriter();
  JournalWriter(const JournalWriter&) = delete;
  JournalWriter& operator=(const JournalWriter&) = delete;
  // One subject's rows and its "done" line, in one write. Throws std::runtime_error.
  void append(int index, const std::vector<TrialRow>& rows);
  // Closes and deletes the file, once the final trials.csv is in place.
  void remove();

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace klopfdog::study
