#include "klopfdog/study/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

namespace klopfdog::study {

namespace {

int index_of(const std::string& name, const auto& names) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (name == names[i]) return static_cast<int>(i);
  }
  return -1;
}

std::string cell(const Statistic& s) {
  if (s.successes == 0) return "– (0/" + std::to_string(s.trials) + ")";
  char text[96];
  std::snprintf(text, sizeof text, "%.2f (%.2f)", s.mean, s.sd);
  std::string out = text;
  if (s.successes < s.trials)
    out += " [" + std::to_string(s.successes) + "/" + std::to_string(s.trials) + "]";
  return out;
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : ", ") + ("`" + item + "`");
  return out;
}

void add_unique(std::vector<std::string>& list, const std::string& item) {
  if (std::find(list.begin(), list.end(), item) == list.end()) list.push_back(item);
}

void add_section(std::ostringstream& out, const StatisticsText& statistics, const std::string& name,
                 const std::string& heading) {
  const auto found = statistics.find(name);
  if (found == statistics.end()) return;
  out << "\n" << heading << found->second;
}

}  // namespace

Statistic statistic(const std::vector<double>& values, int trials) {
  Statistic s;
  s.trials = trials;
  s.successes = static_cast<int>(values.size());
  if (values.empty()) return s;
  double sum = 0.0;
  for (double v : values) sum += v;
  s.mean = sum / static_cast<double>(values.size());
  if (values.size() > 1) {
    double squares = 0.0;
    for (double v : values) squares += (v - s.mean) * (v - s.mean);
    s.sd = std::sqrt(squares / static_cast<double>(values.size() - 1));
  }
  return s;
}

Summary summarise(const std::vector<TrialRow>& rows) {
  Summary summary;
  std::array<std::array<std::vector<double>, 3>, 2> finding;
  std::array<std::array<int, 3>, 2> finding_trials{};
  std::array<std::vector<double>, 2> training, first;
  std::array<int, 2> training_trials{}, first_trials{};
  std::set<int> subjects;
  for (const auto& row : rows) {
    subjects.insert(row.subject);
    add_unique(summary.versions, row.version);
    add_unique(summary.study_seeds, std::to_string(row.study_seed));
    add_unique(summary.parameters, row.parameters);
    add_unique(summary.set_orders, row.set_order);
    const int set = index_of(row.set, kSets);
    if (set < 0) continue;
    const auto s = static_cast<std::size_t>(set);
    if (row.phase == "finding_us") {
      const int action = index_of(row.action, kActions);
      if (action < 0) continue;
      const auto a = static_cast<std::size_t>(action);
      ++finding_trials[s][a];
      if (row.success) finding[s][a].push_back(row.time_s);
    } else {
      ++training_trials[s];
      if (row.success) training[s].push_back(row.time_s);
      const bool trained_first = row.trial == 1;
      first_trials[s] += trained_first ? 1 : 0;
      if (trained_first && row.success) first[s].push_back(row.time_s);
      if (!row.success) {
        // No verdict means the task was never tried: a button still failed after max_pairings.
        const auto why =
            row.judge.empty() ? "gave up training a button (pairings " + row.pairings + ")" : row.judge;
        summary.failures.push_back("subject " + std::to_string(row.subject) + ", " + row.set + ": " + why);
      }
    }
  }
  for (std::size_t s = 0; s < 2; ++s) {
    for (std::size_t a = 0; a < 3; ++a)
      summary.finding[s][a] = statistic(finding[s][a], finding_trials[s][a]);
    summary.training[s] = statistic(training[s], training_trials[s]);
    summary.training_first[s] = statistic(first[s], first_trials[s]);
  }
  summary.subjects = static_cast<int>(subjects.size());
  return summary;
}

std::string markdown_report(const Summary& summary, const std::string& fig8_png,
                            const std::string& table2_png, const StatisticsText& statistics) {
  std::ostringstream out;
  const bool people = summary.parameters.size() == 1 && summary.parameters[0] == "person";
  out << "# klopfdog study report\n\n"
      << (people ? "People (klopfdog teach --study) train" : "Virtual subjects train")
      << " the simulated ERS-7 as in Yamada & Yamaguchi (2004), section 6: first they find the "
         "US of each behaviour, installed one at a time in random order; then they train the three back "
         "buttons by "
         "classical conditioning with each behaviour set and perform the task (docs/study.md).\n\n"
      << "- subjects: " << summary.subjects << "\n- klopfdog version: " << joined(summary.versions)
      << "\n- study seed: " << joined(summary.study_seeds) << " (subject i's seed derives from it and i)"
      << "\n- orders of behaviour sets: " << joined(summary.set_orders)
      << "\n- configurations: `natural.yaml`, `unnatural.yaml` (finding US), `natural-training.yaml`, "
         "`unnatural.yaml` (training)"
      << "\n- subject parameters: " << joined(summary.parameters) << "\n\n";

  out << "## Finding US (the paper's Fig. 8)\n\nTime to find each US in seconds: mean (sd) over the subjects "
         "who "
         "found it; [found/trials] when some gave up. Whether the difference is more than chance: the "
         "paired statistics below.\n\n| action | natural, ours | unnatural, ours | "
         "natural mean lower? |"
         " paper |\n| --- | --- | --- | --- | --- |\n";
  for (std::size_t a = 0; a < 3; ++a) {
    const auto& n = summary.finding[0][a];
    const auto& u = summary.finding[1][a];
    const bool both = n.successes > 0 && u.successes > 0;
    out << "| " << kActions[a] << " | " << cell(n) << " | " << cell(u) << " | "
        << (both ? (n.mean < u.mean ? "yes" : "no") : "–") << " | natural faster |\n";
  }
  if (!fig8_png.empty()) out << "\n![Fig. 8 analogue](" << fig8_png << ")\n";
  add_section(out, statistics, "fig8", "");

  out << "\n## Classical conditioning (the paper's Table 2)\n\nTime to finish training, seconds: mean (sd) "
         "over "
         "the runs whose task the judge passed.\n\n| | natural behaviour | unnatural behaviour |\n| --- | "
         "--- | --- |\n";
  char paper[128];
  std::snprintf(paper, sizeof paper, "| paper (4 subjects) | %.1f (%.2f) | %.2f (%.2f) |\n",
                kPaperNaturalMean, kPaperNaturalSd, kPaperUnnaturalMean, kPaperUnnaturalSd);
  out << paper << "| ours | " << cell(summary.training[0]) << " | " << cell(summary.training[1]) << " |\n"
      << "| ours, when trained first | " << cell(summary.training_first[0]) << " | "
      << cell(summary.training_first[1]) << " |\n";
  if (!table2_png.empty()) out << "\n![Table 2 analogue](" << table2_png << ")\n";
  add_section(out, statistics, "table2", "");
  out << "\n## Failed runs\n\n";
  if (summary.failures.empty()) out << "None: the judge passed every training run.\n";
  for (const auto& failure : summary.failures) out << "- " << failure << "\n";
  add_section(out, statistics, "power", "## How many people the study needs (power)\n\n");
  add_section(out, statistics, "methods", "## Statistical methods\n\n");
  return out.str();
}

}  // namespace klopfdog::study
