// What `klopfdog experiment` and `klopfdog merge` write into an output folder:
// the trial CSV, the plots and statistics (study/plots.py: matplotlib, SciPy) and the
// report, as Markdown and as one self-contained HTML page. Both go through here, so a
// merge of shards writes what a single run writes.
#pragma once

#include <string>
#include <vector>

#include "klopfdog/study/trial_table.hpp"

namespace klopfdog::study {

struct OutputPaths {
  std::string csv, report, html, fig8, table2;
  bool plotted = false;
};

struct OutputOptions {
  bool power = false;  // also the power of studies of 2 to 40 people (power.png; some seconds)
};

// Writes trials.csv, fig8.png, fig8_km.png, table2.png, figures.json, report.md and
// report.html into `dir` (and power.png with options.power). Throws std::runtime_error
// when a file cannot be written; a failed plot is reported on stderr and left out of
// the report, and then there is no report.html.
OutputPaths write_outputs(const std::vector<study::TrialRow>& rows, const std::string& dir,
                          const OutputOptions& options = {});
void write_csv(const std::vector<study::TrialRow>& rows, const std::string& path);

// A sensitivity sweep: one study per value of a subject parameter, in dir/NAME=VALUE/.
struct Sweep {
  std::string name;
  std::vector<std::string> values;
  std::string folder(const std::string& dir, const std::string& value) const {
    return dir + "/" + name + "=" + value;
  }
};
// Parses NAME=V1,V2,... and checks every value against the subject parameters; throws
// std::invalid_argument saying what is wrong.
Sweep parse_sweep(const std::string& text);
// Plots Fig. 8's effects and Table 2's means against the values (each point's
// figures.json) into dir/sweep.png and dir/sweep.md; false when the plot failed.
bool write_sweep(const Sweep& sweep, const std::string& dir);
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
