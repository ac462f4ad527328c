// klopfdog experiment: virtual subjects go through the paper's two phases with the
// simulated dog (docs/study.md), in worker processes over both cores, and the
// trial CSV, the plots and the report are written into the output folder.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "cli.hpp"
#include "klopfdog/core/config_file.hpp"
#include "klopfdog/study/bridge_arena.hpp"
#include "klopfdog/study/outputs.hpp"
#include "klopfdog/study/report.hpp"
#include "klopfdog/study/study.hpp"

namespace {

using namespace klopfdog;

const char* kUsage =
    "usage: klopfdog experiment --subjects N --seed S [--set natural|unnatural|both] [--out DIR]\n"
    "                           [--shard K/N] [--jobs J] [--phases both|finding|training]\n"
    "                           [--param NAME=VALUE ...] [--config-dir DIR] [--traces DIR] [--lcm-logs DIR]\n"
    "                           [--over-lcm [--lcm-url URL]] [--power] [--sweep NAME=V1,V2,...]\n"
    "  Runs N virtual subjects through finding the US and training (docs/study.md) and writes\n"
    "  DIR/trials.csv, the plots, DIR/figures.json, DIR/report.md and DIR/report.html (default\n"
    "  DIR: study), with the statistics of docs/study.md#statistics. --power adds the power of\n"
    "  studies of 2 to 40 people, resampled from the subjects (DIR/power.png). --sweep runs the\n"
    "  study at each value of a subject parameter into DIR/NAME=V/ and plots Fig. 8's effects and\n"
    "  Table 2's means against it (DIR/sweep.png, DIR/sweep.md); with --shard, each point's CSV.\n"
    "  --shard K/N runs only subjects i with i % N == K-1 and writes only DIR/trials.csv;\n"
    "  `klopfdog merge` combines the shards' CSVs into the report a single run gives.\n"
    "  --jobs: worker processes (default 2). --param sets a subject parameter, e.g.\n"
    "  --param prior_strength=0. --traces DIR writes every trial's brain trace as CSV, --lcm-logs DIR\n"
    "  every trial as an LCM log (klopfdog brain --replay LOG --check reproduces it). --over-lcm runs\n"
    "  every trial's brain as a klopfdog brain process over LCM, in lockstep: the same rows.\n";

std::string own_directory() {
  char path[4096];
  const ssize_t n = ::readlink("/proc/self/exe", path, sizeof path - 1);
  if (n <= 0) return ".";
  path[n] = '\0';
  const std::string text(path);
  return text.substr(0, text.rfind('/'));
}

int parse_int(const std::string& text, const char* what) {
  std::size_t used = 0;
  const long value = std::stol(text, &used);
  if (used != text.size())
    throw cli::UsageError(std::string(what) + ": '" + text + "' is not a whole number");
  return static_cast<int>(value);
}

void parse_shard(const std::string& text, int& shard, int& shards) {
  const auto slash = text.find('/');
  if (slash == std::string::npos) throw cli::UsageError("--shard must be K/N");
  shard = parse_int(text.substr(0, slash), "--shard");
  shards = parse_int(text.substr(slash + 1), "--shard");
  if (shards < 1 || shard < 1 || shard > shards) throw cli::UsageError("--shard K/N needs 1 <= K <= N");
}

study::StudyConfig read_config(cli::Arguments& args) {
  study::StudyConfig config;
  config.subjects = parse_int(args.option("subjects", "4"), "--subjects");
  config.seed = std::stoull(args.option("seed", "1"));
  if (!study::parse_set_choice(args.option("set", "both"), config.sets)) {
    throw cli::UsageError("--set must be natural, unnatural or both");
  }
  const auto phases = args.option("phases", "both");
  if (phases != "both" && phases != "finding" && phases != "training") {
    throw cli::UsageError("--phases must be both, finding or training");
  }
  config.finding = phases != "training";
  config.training = phases != "finding";
  config.config_dir = args.option("config-dir", KLOPFDOG_CONFIG_DIR);
  config.trace_dir = args.option("traces", "");
  config.lcm_log_dir = args.option("lcm-logs", "");
  const auto brain_program = args.flag("over-lcm") ? own_directory() + "/klopfdog-brain" : std::string();
  config.arena = study::simulated_dog(brain_program, args.option("lcm-url", ""));
  config.version = KLOPFDOG_VERSION;
  for (auto param = args.option("param", ""); !param.empty(); param = args.option("param", "")) {
    const auto equals = param.find('=');
    if (equals == std::string::npos ||
        !study::set_parameter(config.parameters, param.substr(0, equals), param.substr(equals + 1))) {
      throw cli::UsageError("--param '" + param + "': unknown name or bad value (names: docs/study.md)");
    }
  }
  if (config.subjects < 1 || config.subjects > 1000000)
    throw cli::UsageError("--subjects must be from 1 to 1000000");
  return config;
}

// Runs the subjects of one shard (or all) and writes the CSV, or the whole report.
int run_experiment(const study::StudyConfig& config, const std::vector<int>& subjects, int jobs,
                   const std::string& out, const std::string& shard_text,
                   const study::OutputOptions& options) {
  study::ProgressBar bar("klopfdog experiment: subjects");
  auto rows =
      study::run_subjects(config, subjects, jobs, [&](int done, int total) { bar.update(done, total); });
  bar.finish();
  if (!shard_text.empty()) {
    // Each row says which shard of how many it is, so a merge can tell one missing.
    for (auto& row : rows) row.shard = shard_text;
    std::filesystem::create_directories(out);
    study::write_csv(rows, out + "/trials.csv");
    std::printf("klopfdog experiment: shard %s: %zu subjects, %zu trials in %s/trials.csv\n",
                shard_text.c_str(), subjects.size(), rows.size(), out.c_str());
    return cli::kExitOk;
  }
  const auto paths = study::write_outputs(rows, out, options);
  const auto summary = study::summarise(rows);
  std::printf("klopfdog experiment: %d subjects, %zu trials; report %s\n", summary.subjects, rows.size(),
              paths.report.c_str());
  for (std::size_t s = 0; s < 2; ++s) {
    const auto& t = summary.training[s];
    if (t.trials > 0) {
      std::printf("  %-9s training: %d/%d tasks passed, %.1f s (sd %.1f) to finish\n", study::kSets[s],
                  t.successes, t.trials, t.mean, t.sd);
    }
  }
  return paths.plotted ? cli::kExitOk : cli::kExitFailure;
}

// Every point of a sweep is a study of its own, in DIR/NAME=VALUE/; then the sweep's plot.
int run_sweep(const study::StudyConfig& config, const study::Sweep& sweep, const std::vector<int>& subjects,
              int jobs, const std::string& out, const std::string& shard_text,
              const study::OutputOptions& options) {
  int status = cli::kExitOk;
  for (const auto& value : sweep.values) {
    auto point = config;
    study::set_parameter(point.parameters, sweep.name, value);
    std::printf("klopfdog experiment: %s=%s\n", sweep.name.c_str(), value.c_str());
    const int result = run_experiment(point, subjects, jobs, sweep.folder(out, value), shard_text, options);
    if (result != cli::kExitOk) status = result;
  }
  if (shard_text.empty() && !study::write_sweep(sweep, out)) status = cli::kExitFailure;
  return status;
}

study::Sweep read_sweep(cli::Arguments& args) {
  const auto text = args.option("sweep", "");
  if (text.empty()) return {};
  try {
    return study::parse_sweep(text);
  } catch (const std::invalid_argument& e) {
    throw cli::UsageError(e.what());
  }
}

}  // namespace

int main(int argc, char** argv) {
  return cli::run_command("klopfdog experiment", kUsage, argc, argv, [](cli::Arguments& args) -> cli::Job {
    const auto config = read_config(args);
    int shard = 1, shards = 1;
    auto shard_text = args.option("shard", "");
    if (!shard_text.empty()) {
      parse_shard(shard_text, shard, shards);
      shard_text = std::to_string(shard) + "/" + std::to_string(shards);
    }
    const int jobs = parse_int(args.option("jobs", "2"), "--jobs");
    const auto out = args.option("out", "study");
    const study::OutputOptions options{.power = args.flag("power")};
    const auto sweep = read_sweep(args);
    args.positional();
    if (jobs < 1 || jobs > 256) throw cli::UsageError("--jobs must be from 1 to 256");
    study::check_configs(config);
    const auto subjects = study::shard_subjects(config.subjects, shard, shards);
    if (subjects.empty()) throw cli::UsageError("shard " + shard_text + " holds no subjects");
    if (!sweep.values.empty())
      return [=] { return run_sweep(config, sweep, subjects, jobs, out, shard_text, options); };
    return [=] { return run_experiment(config, subjects, jobs, out, shard_text, options); };
  });
}
