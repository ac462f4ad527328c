// A study: N virtual subjects, each going through the paper's two phases
// (section 6.1), every trial one row. Subject i's seed derives from the study
// seed and i alone, so any share of the subjects (a shard) gives exactly the rows
// a single run gives for them.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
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

// Runs the subjects in `workers` processes (fork), each with its own simulator.
// `progress(done, total)` is called in this process as subjects finish. Rows come
// back sorted by subject and trial, whatever order the workers finished in.
std::vector<TrialRow> run_subjects(const StudyConfig& config, const std::vector<int>& subjects, int workers,
                                   const std::function<void(int, int)>& progress);

}  // namespace klopfdog::study
