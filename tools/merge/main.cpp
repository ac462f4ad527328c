// klopfdog merge: combines the trial CSVs of a study's shards into the folder a
// single run writes (the same CSV, plots and report), or, for a sweep, each point's.
#include <cstdio>
#include <set>
#include <stdexcept>
#include <string>

#include "cli.hpp"
#include "klopfdog/study/outputs.hpp"
#include "klopfdog/study/report.hpp"

namespace {

using namespace klopfdog;

const char* kUsage =
    "usage: klopfdog merge [--out DIR] [--power] SHARD.csv...\n"
    "       klopfdog merge [--out DIR] [--power] --sweep NAME=V1,V2,... SHARD_DIR...\n"
    "  Reads the shards' trial CSVs (klopfdog experiment --shard K/N), checks that they come from\n"
    "  one study and hold each subject once, and writes DIR/trials.csv, the plots, report.md and\n"
    "  report.html (default DIR: study). --power as for klopfdog experiment. With --sweep, each\n"
    "  SHARD_DIR is a shard's --out of `klopfdog experiment --sweep ... --shard K/N`: every point's\n"
    "  SHARD_DIR/NAME=V/trials.csv are merged into DIR/NAME=V/, then the sweep's plot is drawn.\n";

// The shards' rows, sorted; each subject once, one study seed.
std::vector<study::TrialRow> merged_rows(const std::vector<std::string>& inputs) {
  std::vector<study::TrialRow> rows;
  std::set<int> seen;
  for (const auto& path : inputs) {
    std::set<int> here;
    for (auto& row : study::read_csv(path)) {
      if (seen.count(row.subject))
        throw cli::UsageError(path + ": subject " + std::to_string(row.subject) + " is in two shards");
      if (!rows.empty() && row.study_seed != rows.front().study_seed)
        throw cli::UsageError(path + ": another study's seed");
      here.insert(row.subject);
      rows.push_back(std::move(row));
    }
    seen.insert(here.begin(), here.end());
  }
  study::sort_rows(rows);
  return rows;
}

std::size_t subjects_in(const std::vector<study::TrialRow>& rows) {
  std::set<int> subjects;
  for (const auto& row : rows) subjects.insert(row.subject);
  return subjects.size();
}

cli::Job merge_sweep(const study::Sweep& sweep, const std::vector<std::string>& folders,
                     const std::string& out, const study::OutputOptions& options) {
  std::vector<std::vector<study::TrialRow>> points;
  for (const auto& value : sweep.values) {
    std::vector<std::string> inputs;
    for (const auto& folder : folders) inputs.push_back(sweep.folder(folder, value) + "/trials.csv");
    points.push_back(merged_rows(inputs));
  }
  return [sweep, points, out, options] {
    int status = cli::kExitOk;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const auto paths = study::write_outputs(points[i], sweep.folder(out, sweep.values[i]), options);
      std::printf("klopfdog merge: %s=%s: %zu subjects; report %s\n", sweep.name.c_str(),
                  sweep.values[i].c_str(), subjects_in(points[i]), paths.report.c_str());
      if (!paths.plotted) status = cli::kExitFailure;
    }
    return study::write_sweep(sweep, out) ? status : cli::kExitFailure;
  };
}

}  // namespace

// Reading and checking the shards is the input; writing the report is the job.
int main(int argc, char** argv) {
  return cli::run_command("klopfdog merge", kUsage, argc, argv, [](cli::Arguments& args) -> cli::Job {
    const auto out = args.option("out", "study");
    const study::OutputOptions options{.power = args.flag("power")};
    const auto sweep_text = args.option("sweep", "");
    const auto inputs = args.positional();
    if (inputs.empty()) throw cli::UsageError("name at least one shard");
    if (!sweep_text.empty()) {
      try {
        return merge_sweep(study::parse_sweep(sweep_text), inputs, out, options);
      } catch (const std::invalid_argument& e) {
        throw cli::UsageError(e.what());
      }
    }
    const auto rows = merged_rows(inputs);
    return [rows, out, options, shards = inputs.size()] {
      const auto paths = study::write_outputs(rows, out, options);
      std::printf("klopfdog merge: %zu shards, %zu subjects, %zu trials; report %s\n", shards,
                  subjects_in(rows), rows.size(), paths.report.c_str());
      return paths.plotted ? cli::kExitOk : cli::kExitFailure;
    };
  });
}
