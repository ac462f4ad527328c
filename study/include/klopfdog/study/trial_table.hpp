// The trial CSV: one row per trial of either phase. Columns: docs/study.md.
// Numbers are written with fixed decimals, so a table read back and written again
// is byte-identical (merging shards relies on it).
#pragma once

#include <cstdint>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace klopfdog::study {

struct TrialRow {
  std::string version;  // klopfdog's version
  std::uint64_t study_seed = 0;
  int subject = 0;  // index in the study, 0-based
  std::uint64_t subject_seed = 0;
  std::string set_order;  // the sets in the order this subject trained them, '+'-separated
  std::string phase;      // finding_us | training
  int trial = 0;          // 1-based, within the subject's phase
  std::string set;        // natural | unnatural
  std::string action;     // finding_us: the action sought; training: "task"
  std::string us;         // finding_us: the installed US; training: the US of forward+sit+backward
  std::string config;     // the brain configuration's file name
  std::uint64_t sim_seed = 0;
  int success = 0;       // finding_us: found; training: the task judged a success
  double time_s = 0.0;   // time to find / time to finish (or to give up)
  int attempts = 0;      // finding_us: gestures tried; training: tries of a button alone
  std::string pairings;  // training: pairings per button, forward+sit+backward
  int slips = 0;         // training: pairings given the other set's US
  int task_attempts = 0;
  double forward_m = 0.0;  // training: the judge's figures for the last task attempt
  double sit_s = 0.0;
  double return_m = 0.0;
  std::string judge;          // training: the judge's reason ("ok" on success)
  std::string tried;          // finding_us: the gestures tried, '+'-separated
  std::string parameters;     // the subject model's parameters, key=value;...
  std::string shard = "1/1";  // which shard of how many ran it (K/N); a whole study is 1/1
};

class TableError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

const std::string& trial_header();
std::string format_row(const TrialRow& row);
TrialRow parse_row(const std::string& line, const std::string& where);  // throws TableError
// The same for a row of a table of `columns` columns: the present count, or one less
// for a table written before rows carried their shard (read as shard 1/1).
TrialRow parse_row(const std::string& line, const std::string& where, int columns);
void write_table(std::ostream& out, const std::vector<TrialRow>& rows);
std::vector<TrialRow> read_table(std::istream& in, const std::string& name);  // throws TableError
void sort_rows(std::vector<TrialRow>& rows);  // by subject, then phase order, then trial

}  // namespace klopfdog::study
