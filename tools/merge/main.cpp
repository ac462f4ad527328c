// klopfdog merge: combines the trial CSVs of a study's shards into the folder a
// single run writes (the same CSV, plots and report).
#include <cstdio>
#include <set>
#include <string>

#include "cli.hpp"
#include "klopfdog/study/outputs.hpp"
#include "klopfdog/study/report.hpp"

namespace {

const char* kUsage =
    "usage: klopfdog merge [--out DIR] [--power] SHARD.csv...\n"
    "  Reads the shards' trial CSVs (klopfdog experiment --shard K/N), checks that they come from\n"
    "  one study and hold each subject once, and writes DIR/trials.csv, the plots, report.md and\n"
    "  report.html (default DIR: study). --power as for klopfdog experiment.\n";

}  // namespace

// Reading and checking the shards is the input; writing the report is the job.
int main(int argc, char** argv) {
  using namespace klopfdog;
  return cli::run_command("klopfdog merge", kUsage, argc, argv, [](cli::Arguments& args) -> cli::Job {
    const auto out = args.option("out", "study");
    const study::OutputOptions options{.power = args.flag("power")};
    const auto inputs = args.positional();
    if (inputs.empty()) throw cli::UsageError("name at least one shard CSV");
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
    return [rows, out, options, shards = inputs.size(), subjects = seen.size()] {
      const auto paths = study::write_outputs(rows, out, options);
      std::printf("klopfdog merge: %zu shards, %zu subjects, %zu trials; report %s\n", shards, subjects,
                  rows.size(), paths.report.c_str());
      return paths.plotted ? cli::kExitOk : cli::kExitFailure;
    };
  });
}
