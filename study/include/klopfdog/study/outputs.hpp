// What `klopfdog experiment` and `klopfdog merge` write into an output folder:
// the trial CSV, the plots (tools/study/plots.py, matplotlib) and the report.
// Both go through here, so a merge of shards writes what a single run writes.
#pragma once

#include <string>
#include <vector>

#include "klopfdog/study/trial_table.hpp"

namespace klopfdog::study {

struct OutputPaths {
  std::string csv, report, fig8, table2;
  bool plotted = false;
};

// Writes trials.csv, fig8.png, table2.png, figures.json and report.md into `dir`.
// Throws std::runtime_error when a file cannot be written; a failed plot is reported
// on stderr and left out of the report.
OutputPaths write_outputs(const std::vector<study::TrialRow>& rows, const std::string& dir);
void write_csv(const std::vector<study::TrialRow>& rows, const std::string& path);
std::vector<study::TrialRow> read_csv(const std::string& path);

// A one-line progress bar on stderr, drawn only when stderr is a terminal.
class ProgressBar {
 public:
  explicit ProgressBar(std::string what);
  void update(int done, int total);
  void finish();

 private:
  std::string what_;
  bool terminal_;
  double started_;
};

}  // namespace klopfdog::study
