// What a study's trials say, as the paper reports it: Fig. 8 (mean and sd of the
// time to find each US, natural against unnatural) and Table 2 (mean and sd of
// the time to finish training), and the Markdown report that puts ours beside
// the paper's. Computed from the rows alone, so shards merged give the same report.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include "klopfdog/study/trial_table.hpp"

namespace klopfdog::study {

struct Statistic {
  int trials = 0;     // trials of this cell
  int successes = 0;  // found / task succeeded: the mean and sd are over these
  double mean = 0.0;
  double sd = 0.0;  // sample standard deviation (n - 1); 0 for fewer than two
};

inline constexpr std::array<const char*, 2> kSets{"natural", "unnatural"};
inline constexpr std::array<const char*, 3> kActions{"forward", "sit", "backward"};

struct Summary {
  std::array<std::array<Statistic, 3>, 2> finding{};  // [set][action]
  std::array<Statistic, 2> training{};                // [set]
  std::array<Statistic, 2> training_first{};          // [set], when trained first (order effect)
  int subjects = 0;
  std::vector<std::string> versions, study_seeds, parameters, set_orders, failures;
};

// The paper's own figures (Table 2; Fig. 8 is given as a bar chart whose values are
// not printed, only its finding: natural faster for all three actions).
inline constexpr double kPaperNaturalMean = 198.5, kPaperNaturalSd = 40.88;
inline constexpr double kPaperUnnaturalMean = 177.75, kPaperUnnaturalSd = 28.34;

Summary summarise(const std::vector<TrialRow>& rows);
Statistic statistic(const std::vector<double>& values, int trials);

// The statistics sections plots.py computes (SciPy; docs/study.md#statistics), by name:
// "fig8" and "table2" follow their tables, "power" and "methods" close the report.
using StatisticsText = std::map<std::string, std::string>;

// `fig8_png` and `table2_png` name the PNG files beside the report; empty ones are left
// out, as are sections `statistics` lacks.
std::string markdown_report(const Summary& summary, const std::string& fig8_png,
                            const std::string& table2_png, const StatisticsText& statistics = {});

}  // namespace klopfdog::study
