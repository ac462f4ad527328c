#include "klopfdog/study/trial_table.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "klopfdog/core/csv.hpp"

namespace klopfdog::study {

namespace {

constexpr int kColumns = 25;

std::string fixed(double value, int decimals) {
  char text[48];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

// Free text never holds the separator.
std::string clean(std::string text) {
  std::replace(text.begin(), text.end(), ',', ';');
  std::replace(text.begin(), text.end(), '\n', ' ');
  return text;
}

int phase_rank(const std::string& phase) { return phase == "finding_us" ? 0 : 1; }

}  // namespace

const std::string& trial_header() {
  static const std::string header =
      "version,study_seed,subject,subject_seed,set_order,phase,trial,set,action,us,config,sim_seed,success,"
      "time_s,"
      "attempts,pairings,slips,task_attempts,forward_m,sit_s,return_m,judge,tried,parameters,shard";
  return header;
}

std::string format_row(const TrialRow& r) {
  std::ostringstream out;
  out << clean(r.version) << ',' << r.study_seed << ',' << r.subject << ',' << r.subject_seed << ','
      << clean(r.set_order) << ',' << r.phase << ',' << r.trial << ',' << r.set << ',' << r.action << ','
      << r.us << ',' << clean(r.config) << ',' << r.sim_seed << ',' << r.success << ',' << fixed(r.time_s, 3)
      << ',' << r.attempts << ',' << r.pairings << ',' << r.slips << ',' << r.task_attempts << ','
      << fixed(r.forward_m, 3) << ',' << fixed(r.sit_s, 3) << ',' << fixed(r.return_m, 3) << ','
      << clean(r.judge) << ',' << clean(r.tried) << ',' << clean(r.parameters) << ',' << clean(r.shard);
  return out.str();
}

TrialRow parse_row(const std::string& line, const std::string& where) {
  return parse_row(line, where, kColumns);
}

// `columns`: kColumns, or one less for a table written before rows carried their shard.
TrialRow parse_row(const std::string& line, const std::string& where, int columns) {
  auto f = core::split_csv_line(line);
  if (static_cast<int>(f.size()) != columns) {
    throw TableError(where + ": expected " + std::to_string(columns) + " columns, found " +
                     std::to_string(f.size()));
  }
  if (columns < kColumns) f.push_back("1/1");  // a whole study, as every such table was read
  TrialRow r;
  try {
    r.version = f[0];
    r.study_seed = std::stoull(f[1]);
    r.subject = std::stoi(f[2]);
    r.subject_seed = std::stoull(f[3]);
    r.set_order = f[4];
    r.phase = f[5];
    r.trial = std::stoi(f[6]);
    r.set = f[7];
    r.action = f[8];
    r.us = f[9];
    r.config = f[10];
    r.sim_seed = std::stoull(f[11]);
    r.success = std::stoi(f[12]);
    r.time_s = std::stod(f[13]);
    r.attempts = std::stoi(f[14]);
    r.pairings = f[15];
    r.slips = std::stoi(f[16]);
    r.task_attempts = std::stoi(f[17]);
    r.forward_m = std::stod(f[18]);
    r.sit_s = std::stod(f[19]);
    r.return_m = std::stod(f[20]);
    r.judge = f[21];
    r.tried = f[22];
    r.parameters = f[23];
    r.shard = f[24];
  } catch (const std::exception&) {
    throw TableError(where + ": a number was expected");
  }
  if (r.phase != "finding_us" && r.phase != "training")
    throw TableError(where + ": unknown phase '" + r.phase + "'");
  return r;
}

void write_table(std::ostream& out, const std::vector<TrialRow>& rows) {
  out << trial_header() << '\n';
  for (const auto& row : rows) out << format_row(row) << '\n';
}

std::vector<TrialRow> read_table(std::istream& in, const std::string& name) {
  std::string line;
  // A table from before the shard column (klopfdog 0.1.0 until 2026-12-16) still reads.
  static const std::string before_shards = trial_header().substr(0, trial_header().rfind(','));
  if (!std::getline(in, line) || (line != trial_header() && line != before_shards))
    throw TableError(name + ":1: not a klopfdog trial table");
  const int columns = line == trial_header() ? kColumns : kColumns - 1;
  std::vector<TrialRow> rows;
  for (int number = 2; std::getline(in, line); ++number) {
    if (!line.empty()) rows.push_back(parse_row(line, name + ":" + std::to_string(number), columns));
  }
  return rows;
}

void sort_rows(std::vector<TrialRow>& rows) {
  std::stable_sort(rows.begin(), rows.end(), [](const TrialRow& a, const TrialRow& b) {
    if (a.subject != b.subject) return a.subject < b.subject;
    if (phase_rank(a.phase) != phase_rank(b.phase)) return phase_rank(a.phase) < phase_rank(b.phase);
    return a.trial < b.trial;
  });
}

}  // namespace klopfdog::study
