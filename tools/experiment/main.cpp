// klopfdog experiment: virtual subjects go through the paper's two phases with the
// simulated dog (docs/study.md), in worker processes over both cores, and the
// trial CSV, the plots and the report are written into the output folder.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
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
    "                           [--resume]\n"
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
    "  every trial's brain as a klopfdog brain process over LCM, in lockstep: the same rows.\n"
    "  Each worker takes the next subject as it finishes one. Each finished subject's rows go at\n"
    "  once to DIR/trials.csv.partial (deleted when DIR/trials.csv is written); when stderr is not\n"
    "  a terminal (a batch job), DIR/progress.log gets a line per finished subject. --resume\n"
    "  carries on after a crash, a kill or an scancel: it keeps the subjects DIR/trials.csv.partial\n"
    "  holds and runs only the missing ones (refused, exit 2, when the file was made with other\n"
    "  options); without --resume an existing DIR/trials.csv.partial is replaced.\n";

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

// One study into one folder: a whole run, a shard, or a point of a sweep.
struct Run {
  study::StudyConfig config;
  std::vector<int> subjects;
  int jobs = 2;
  std::string out, shard_text;
  study::OutputOptions options;
  bool resume = false;
  study::JournalContents kept;  // what --resume found in DIR/trials.csv.partial

  std::string journal() const { return out + "/trials.csv.partial"; }
  std::string header() const { return study::journal_header(config, shard_text); }
};

// A line a finished subject in DIR/progress.log when stderr is no terminal (a batch
// job's log would otherwise hold nothing until the end); appended to on --resume.
class ProgressLog {
 public:
  ProgressLog(const std::string& path, bool append) {
    if (::isatty(2) == 1) return;
    out_.open(path, append ? std::ios::app : std::ios::trunc);
    if (!out_) throw std::runtime_error("cannot write " + path);
  }
  void say(const std::string& text) {
    if (!out_.is_open()) return;
    char stamp[32];
    const std::time_t now = std::time(nullptr);
    std::tm utc{};
    ::gmtime_r(&now, &utc);
    std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", &utc);
    out_ << stamp << ' ' << text << std::endl;  // flushed: tail -f shows it at once
  }
  // `ran` of the subjects were finished by this run, `done` of `total` in all.
  void subject(int index, int done, int total, int ran) {
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
    const double per_hour = elapsed > 0 ? ran * 3600.0 / elapsed : 0.0;
    const double left = ran > 0 ? elapsed * (total - done) / ran : 0.0;
    char text[160];
    std::snprintf(text, sizeof text,
                  "subject %d done: %d/%d subjects, %.0f s elapsed, %.0f subjects/hour, ~%.0f s left", index,
                  done, total, elapsed, per_hour, left);
    say(text);
  }

 private:
  std::ofstream out_;
  std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
};

std::vector<int> missing_subjects(const Run& run) {
  std::vector<int> missing;
  for (int index : run.subjects) {
    if (std::find(run.kept.done.begin(), run.kept.done.end(), index) == run.kept.done.end())
      missing.push_back(index);
  }
  return missing;
}

void say_start(const Run& run, std::size_t missing, ProgressLog& log) {
  const auto total = run.subjects.size();
  if (!run.resume) {
    log.say("started: " + std::to_string(total) + " subjects, " + std::to_string(run.jobs) + " workers");
    return;
  }
  const auto text = run.kept.found
                        ? "resumed from " + run.journal() + ": " + std::to_string(total - missing) + "/" +
                              std::to_string(total) + " subjects done, running " + std::to_string(missing)
                        : "resumed: no " + run.journal() + ", running all " + std::to_string(total);
  std::printf("klopfdog experiment: %s\n", text.c_str());
  log.say(text);
}

// Runs the subjects the progress file lacks, each one's rows into it as it finishes;
// all the rows, sorted as a run without interruption gives them.
std::vector<study::TrialRow> run_missing(const Run& run) {
  std::filesystem::create_directories(run.out);
  const auto missing = missing_subjects(run);
  study::JournalWriter journal(run.journal(), run.header(), run.kept);
  ProgressLog log(run.out + "/progress.log", run.resume);
  say_start(run, missing.size(), log);
  auto rows = run.kept.rows;
  const int total = static_cast<int>(run.subjects.size());
  int done = total - static_cast<int>(missing.size()), ran = 0;
  study::ProgressBar bar("klopfdog experiment: subjects");
  bar.update(0, static_cast<int>(missing.size()));
  study::run_each_subject(run.config, missing, run.jobs,
                          [&](int index, const std::vector<study::TrialRow>& subject_rows) {
                            journal.append(index, subject_rows);
                            rows.insert(rows.end(), subject_rows.begin(), subject_rows.end());
                            bar.update(++ran, static_cast<int>(missing.size()));
                            log.subject(index, ++done, total, ran);
                          });
  bar.finish();
  study::sort_rows(rows);
  return rows;
}

// Runs the subjects of one shard (or all) and writes the CSV, or the whole report.
int run_experiment(const Run& run) {
  auto rows = run_missing(run);
  if (!run.shard_text.empty()) {
    // Each row says which shard of how many it is, so a merge can tell one missing.
    for (auto& row : rows) row.shard = run.shard_text;
    study::write_csv(rows, run.out + "/trials.csv");
    std::filesystem::remove(run.journal());
    std::printf("klopfdog experiment: shard %s: %zu subjects, %zu trials in %s/trials.csv\n",
                run.shard_text.c_str(), run.subjects.size(), rows.size(), run.out.c_str());
    return cli::kExitOk;
  }
  const auto paths = study::write_outputs(rows, run.out, run.options);
  std::filesystem::remove(run.journal());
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
int run_sweep(const std::vector<Run>& points, const study::Sweep& sweep, const std::string& out) {
  int status = cli::kExitOk;
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::printf("klopfdog experiment: %s=%s\n", sweep.name.c_str(), sweep.values[i].c_str());
    const int result = run_experiment(points[i]);
    if (result != cli::kExitOk) status = result;
  }
  if (points.front().shard_text.empty() && !study::write_sweep(sweep, out)) status = cli::kExitFailure;
  return status;
}

// The runs a command line asks for: one, or one a point of the sweep; with --resume,
// each one's progress file read now, so one made with other options is bad input.
std::vector<Run> plan_runs(const Run& base, const study::Sweep& sweep) {
  std::vector<Run> runs;
  if (sweep.values.empty()) runs.push_back(base);
  for (const auto& value : sweep.values) {
    auto point = base;
    study::set_parameter(point.config.parameters, sweep.name, value);
    point.out = sweep.folder(base.out, value);
    runs.push_back(point);
  }
  for (auto& run : runs) {
    if (run.resume) run.kept = study::read_journal(run.journal(), run.header());
  }
  return runs;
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
    Run base;
    base.config = read_config(args);
    int shard = 1, shards = 1;
    base.shard_text = args.option("shard", "");
    if (!base.shard_text.empty()) {
      parse_shard(base.shard_text, shard, shards);
      base.shard_text = std::to_string(shard) + "/" + std::to_string(shards);
    }
    base.jobs = parse_int(args.option("jobs", "2"), "--jobs");
    base.out = args.option("out", "study");
    base.options = study::OutputOptions{.power = args.flag("power")};
    base.resume = args.flag("resume");
    const auto sweep = read_sweep(args);
    args.positional();
    if (base.jobs < 1 || base.jobs > 256) throw cli::UsageError("--jobs must be from 1 to 256");
    study::check_configs(base.config);
    base.subjects = study::shard_subjects(base.config.subjects, shard, shards);
    if (base.subjects.empty()) throw cli::UsageError("shard " + base.shard_text + " holds no subjects");
    const auto runs = plan_runs(base, sweep);
    if (!sweep.values.empty()) return [=] { return run_sweep(runs, sweep, base.out); };
    return [=] { return run_experiment(runs.front()); };
  });
}
