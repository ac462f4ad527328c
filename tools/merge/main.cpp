// klopfdog merge: combines the trial CSVs of a study's shards into the folder a
// single run writes (the same CSV, plots and report), or, for a sweep, each point's.
#include <cstdint>
#include <cstdio>
#include <map>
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
    "  one study (one seed, klopfdog version and set of parameters), that every shard 1..N is\n"
    "  there once and that they hold each subject once (otherwise exit 2), and writes\n"
    "  DIR/trials.csv, the plots, report.md and report.html (default DIR: study). --power as for\n"
    "  klopfdog experiment. With --sweep, each SHARD_DIR is a shard's --out of\n"
    "  `klopfdog experiment --sweep ... --shard K/N`: every point's SHARD_DIR/NAME=V/trials.csv\n"
    "  are merged into DIR/NAME=V/, then the sweep's plot is drawn.\n";

// A study whose shards do not belong together: bad input, exit 2.
class Refused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Shard K of N, from a row's "K/N".
std::pair<int, int> shard_of(const std::string& text, const std::string& path) {
  int k = 0, n = 0;
  char slash = 0, rest = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &k, &slash, &n, &rest) != 3 || slash != '/' || k < 1 || k > n)
    throw Refused(path + ": '" + text + "' is no shard K/N");
  return {k, n};
}

// What every row of a study shares, taken from its first row.
struct Study {
  std::string version, parameters;
  std::uint64_t seed = 0;
  int shards = 0;
  std::string from;  // the file it was taken from
};

void check_same_study(const study::TrialRow& row, const Study& first, const std::string& path) {
  const auto refuse = [&](const std::string& what, const std::string& here, const std::string& there) {
    throw Refused(path + ": " + what + " " + here + ", " + first.from + ": " + there +
                  "; shards of one study share it");
  };
  if (row.study_seed != first.seed)
    refuse("another study's seed:", std::to_string(row.study_seed), std::to_string(first.seed));
  if (row.version != first.version) refuse("made by klopfdog", row.version, first.version);
  if (row.parameters != first.parameters) refuse("other parameters:", row.parameters, first.parameters);
}

// Every shard 1..N given once, each file one shard.
void check_shards(const std::map<int, std::string>& given, int shards) {
  std::string missing;
  for (int k = 1; k <= shards; ++k)
    if (!given.count(k))
      missing += (missing.empty() ? "" : ", ") + std::to_string(k) + "/" + std::to_string(shards);
  if (!missing.empty())
    throw Refused("shard " + missing + " missing: the study has " + std::to_string(shards) + " shards");
}

// The rows of one shard's file: one shard, one study, each subject once.
void add_shard(const std::string& path, Study& first, std::map<int, std::string>& given, std::set<int>& seen,
               std::vector<study::TrialRow>& rows) {
  auto here = study::read_csv(path);
  if (here.empty()) throw Refused(path + ": no trials");
  const std::string shard = here.front().shard;
  const auto [k, n] = shard_of(shard, path);
  if (first.from.empty())
    first = {here.front().version, here.front().parameters, here.front().study_seed, n, path};
  if (n != first.shards)
    throw Refused(path + ": shard " + shard + ", but " + first.from + " is one of " +
                  std::to_string(first.shards) + " shards");
  if (given.count(k)) throw Refused(path + ": shard " + shard + " given twice (" + given[k] + ")");
  given[k] = path;
  std::set<int> subjects;
  for (auto& row : here) {
    if (row.shard != shard) throw Refused(path + ": rows of two shards, " + shard + " and " + row.shard);
    check_same_study(row, first, path);
    if (seen.count(row.subject))
      throw Refused(path + ": subject " + std::to_string(row.subject) + " is in two shards");
    subjects.insert(row.subject);
    row.shard = "1/1";  // merged, the rows are the whole study's, as a single run's are
    rows.push_back(std::move(row));
  }
  seen.insert(subjects.begin(), subjects.end());
}

// The shards' rows, sorted: one study, every shard once, each subject once.
std::vector<study::TrialRow> merged_rows(const std::vector<std::string>& inputs) {
  std::vector<study::TrialRow> rows;
  Study first;
  std::map<int, std::string> given;
  std::set<int> seen;
  for (const auto& path : inputs) add_shard(path, first, given, seen, rows);
  check_shards(given, first.shards);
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
