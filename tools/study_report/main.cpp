// klopfdog study-report: the report of a study with people, from the LCM logs of
// their sessions (klopfdog teach --study, klopfdog study-console, klopfdog web): the experimenter's trial
// marks on STUDY_TRIAL become the same trial CSV, plots and report a virtual study gives.
#include <lcm/eventlog.h>

#include <cstdio>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cli.hpp"
#include "klopfdog/bridge/channels.hpp"
#include "klopfdog/bridge/inbox.hpp"
#include "klopfdog/bridge/validate.hpp"
#include "klopfdog/lcmt_trainer_command.hpp"
#include "klopfdog/study/outputs.hpp"
#include "klopfdog/study/study_marks.hpp"

namespace {

using namespace klopfdog;

const char* kUsage =
    "usage: klopfdog study-report [--out DIR] [--dog NAME] [--power] SESSION.lcmlog...\n"
    "  Without --dog each log's marks are read whatever dog name its channels carry.\n"
    "  Reads the trial marks of klopfdog teach --study or study-console from each log and writes\n"
    "  DIR/trials.csv, the plots, DIR/report.md and DIR/report.html (default DIR: study).\n"
    "  --power   also the power of studies of 2 to 40 people, resampled from these (power.png)\n";

// Whether `channel` carries trial marks: the one dog's given with --dog, else any dog's
// (a log of `klopfdog web` has its session's dog name on every channel).
bool is_study_trial(std::string_view channel, const std::optional<bridge::Channels>& dog) {
  if (dog) return channel == dog->study_trial;
  if (channel == bridge::kStudyTrialChannel) return true;
  const auto slash = channel.rfind('/');
  return slash != std::string_view::npos && channel.substr(slash + 1) == bridge::kStudyTrialChannel &&
         bridge::valid_dog_name(channel.substr(0, slash));
}

// A log's trial marks, each decoded as a live message is; a mark that is not one is
// counted and named on standard error, and the rest of the log still counts.
std::vector<study::StudyMark> marks_of(const std::string& path, const std::optional<bridge::Channels>& dog) {
  lcm_eventlog_t* log = lcm_eventlog_create(path.c_str(), "r");
  if (!log) throw cli::UsageError("cannot read the LCM log " + path);
  std::vector<study::StudyMark> marks;
  long long refused = 0;
  const char* last_problem = nullptr;
  for (lcm_eventlog_event_t* event = lcm_eventlog_read_next_event(log); event;
       event = lcm_eventlog_read_next_event(log)) {
    lcmt_trainer_command m;
    const char* problem = nullptr;
    if (is_study_trial(std::string_view(event->channel, static_cast<std::size_t>(event->channellen)), dog)) {
      if (event->datalen >= 0 &&
          bridge::decode_checked(event->data, static_cast<std::size_t>(event->datalen), m, problem,
                                 bridge::validate_study_mark) == bridge::Verdict::kAccepted) {
        marks.push_back({m.utime, m.note});
      } else {
        ++refused;
        last_problem = problem ? problem : "negative length";
      }
    }
    lcm_eventlog_free_event(event);
  }
  lcm_eventlog_destroy(log);
  if (refused > 0)
    std::fprintf(stderr, "klopfdog study-report: %s: %lld trial marks refused (last: %s)\n", path.c_str(),
                 refused, last_problem);
  return marks;
}

}  // namespace

// Reading the logs' marks is the input; writing the report is the job.
int main(int argc, char** argv) {
  return cli::run_command("klopfdog study-report", kUsage, argc, argv, [](cli::Arguments& args) -> cli::Job {
    const auto out = args.option("out", "study");
    const auto dog_name = args.option("dog", "");
    const study::OutputOptions options{.power = args.flag("power")};
    const auto logs = args.positional();
    if (logs.empty()) throw cli::UsageError("name at least one session log");
    std::optional<bridge::Channels> dog;
    if (!dog_name.empty()) dog.emplace(dog_name);
    // One mark list over all logs, so that a subject's trials are numbered across sessions.
    std::vector<study::StudyMark> marks;
    for (const auto& path : logs) {
      for (auto& mark : marks_of(path, dog)) marks.push_back(mark);
    }
    auto rows = study::rows_from_marks(marks);
    if (rows.empty())
      throw cli::UsageError(
          "the logs hold no complete trial (klopfdog teach --study or study-console marks them)");
    study::sort_rows(rows);
    return [rows, out, options, count = logs.size()] {
      const auto paths = study::write_outputs(rows, out, options);
      std::printf("klopfdog study-report: %zu trials from %zu logs; report %s\n", rows.size(), count,
                  paths.report.c_str());
      return paths.plotted ? cli::kExitOk : cli::kExitFailure;
    };
  });
}
