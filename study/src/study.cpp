#include "klopfdog/study/study.hpp"

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>

#include "klopfdog/core/config_file.hpp"
#include "klopfdog/study/phases.hpp"
#include "klopfdog/study/session_log.hpp"
#include "klopfdog/study/trace.hpp"

namespace klopfdog::study {

namespace {

struct SetFiles {
  std::string finding;   // the set as installed while searching for its US
  std::string training;  // the set as trained (the back buttons are the CS)
};

SetFiles files_of(const std::string& set) {
  if (set == "natural") return {"natural.yaml", "natural-training.yaml"};
  return {"unnatural.yaml", "unnatural.yaml"};
}

core::BrainConfig load(const StudyConfig& config, const std::string& file) {
  return core::load_brain_config((std::filesystem::path(config.config_dir) / file).string());
}

// The US of forward, sit and backward in a brain, in actions::kBrainActions order.
std::array<std::string, 3> us_of_actions(const core::BrainConfig& brain) {
  std::array<std::string, 3> us;
  for (std::size_t i = 0; i < 3; ++i) {
    const int n = brain.neuron_index(actions::action_name(actions::kBrainActions[i]));
    if (n < 0)
      throw std::invalid_argument(std::string("the brain has no action ") +
                                  actions::action_name(actions::kBrainActions[i]));
    us[i] = brain.neurons[static_cast<std::size_t>(n)].us;
  }
  return us;
}

core::BrainConfig with_only(core::BrainConfig brain, actions::Action action) {
  const int n = brain.neuron_index(actions::action_name(action));
  const auto neuron = brain.neurons[static_cast<std::size_t>(n)];
  brain.neurons = {neuron};
  return brain;
}

TrialRow base_row(const StudyConfig& config, int index, const std::string& phase, int trial) {
  TrialRow row;
  row.version = config.version;
  row.study_seed = config.seed;
  row.subject = index;
  row.subject_seed = subject_seed(config, index);
  const auto order = set_order(config, index);
  for (std::size_t i = 0; i < order.size(); ++i) row.set_order += (i ? "+" : "") + order[i];
  row.phase = phase;
  row.trial = trial;
  row.sim_seed =
      derive_seed(row.subject_seed, static_cast<std::uint64_t>(phase == "training" ? 100 + trial : trial));
  row.parameters = config.parameters.describe();
  return row;
}

std::string trial_name(const TrialRow& row) {
  return "subject" + std::to_string(row.subject) + "-" + row.phase + "-" + std::to_string(row.trial) + "-" +
         row.set + "-" + row.action;
}

std::string about(const TrialRow& row) {
  return "version=" + row.version + ";study_seed=" + std::to_string(row.study_seed) +
         ";subject=" + std::to_string(row.subject) + ";subject_seed=" + std::to_string(row.subject_seed) +
         ";set_order=" + row.set_order + ";phase=" + row.phase + ";trial=" + std::to_string(row.trial) +
         ";set=" + row.set + ";action=" + row.action + ";config=" + row.config +
         ";sim_seed=" + std::to_string(row.sim_seed);  // within the note's 256 characters
}

// Runs `phase` on the arena, through an LCM session log and a brain trace when the
// study keeps them. Over the bridge lcm-logger records the wire instead: such an
// arena declines to be recorded here.
template <typename Phase>
auto recorded(const StudyConfig& config, const TrialRow& row, Arena& trial_arena, Phase phase) {
  std::unique_ptr<SessionLog> log;
  Arena* arena = &trial_arena;
  if (!config.lcm_log_dir.empty() && trial_arena.record(nullptr)) {
    std::filesystem::create_directories(config.lcm_log_dir);
    const auto path = std::filesystem::path(config.lcm_log_dir) / (trial_name(row) + ".lcmlog");
    log = std::make_unique<SessionLog>(path.string(), trial_arena, "", about(row));
    arena = log.get();
  }
  auto result = [&] {
    if (config.trace_dir.empty()) return phase(*arena);
    std::filesystem::create_directories(config.trace_dir);
    std::ofstream out(std::filesystem::path(config.trace_dir) / (trial_name(row) + ".csv"));
    BrainTrace trace(out);
    TracedArena traced_arena(*arena, trace);
    return phase(traced_arena);
  }();
  if (log) log->finish();
  return result;
}

std::unique_ptr<Arena> make_arena(const StudyConfig& config, const TrialRow& row,
                                  const core::BrainConfig& brain) {
  if (!config.arena) throw std::logic_error("the study has no arena to run its trials on");
  return config.arena(brain, row.sim_seed, trial_name(row));
}

struct Behaviour {
  std::string set;
  actions::Action action;
};

void run_finding(const StudyConfig& config, int index, Subject& subject, std::vector<TrialRow>& rows) {
  std::vector<Behaviour> behaviours;
  for (const auto& set : set_order(config, index)) {
    for (auto action : actions::kBrainActions) behaviours.push_back({set, action});
  }
  std::shuffle(behaviours.begin(), behaviours.end(),
               subject.random());  // installed in random order (section 6.1.1)
  int trial = 0;
  for (const auto& b : behaviours) {
    auto row = base_row(config, index, "finding_us", ++trial);
    row.set = b.set;
    row.action = actions::action_name(b.action);
    row.config = files_of(b.set).finding;
    const auto brain = with_only(load(config, row.config), b.action);
    row.us = brain.neurons[0].us;
    const auto arena = make_arena(config, row, brain);
    const auto found = recorded(config, row, *arena, [&](Arena& a) { return find_us(subject, a, b.action); });
    row.success = found.found ? 1 : 0;
    row.time_s = found.time_s;
    row.attempts = found.attempts;
    row.tried = found.tried;
    rows.push_back(row);
  }
}

void run_training(const StudyConfig& config, int index, Subject& subject, std::vector<TrialRow>& rows) {
  int trial = 0;
  for (const auto& set : set_order(config, index)) {
    subject.set_practice(trial > 0);
    auto row = base_row(config, index, "training", ++trial);
    row.set = set;
    row.action = "task";
    row.config = files_of(set).training;
    const auto brain = load(config, row.config);
    const auto us = us_of_actions(brain);
    const auto other =
        us_of_actions(load(config, files_of(set == "natural" ? "unnatural" : "natural").finding));
    row.us = us[0] + "+" + us[1] + "+" + us[2];
    const auto arena = make_arena(config, row, brain);
    const auto plan = plan_for(us, other);
    const auto result = recorded(config, row, *arena, [&](Arena& a) {
      return train_and_perform(subject, a, plan, config.thresholds);
    });
    row.success = result.success ? 1 : 0;
    row.time_s = result.time_s;
    row.attempts = result.probes;
    row.pairings = std::to_string(result.pairings[0]) + "+" + std::to_string(result.pairings[1]) + "+" +
                   std::to_string(result.pairings[2]);
    row.slips = result.slips;
    row.task_attempts = result.task_attempts;
    row.forward_m = result.verdict.forward_m;
    row.sit_s = result.verdict.sit_s;
    row.return_m = result.verdict.closest_return_m;
    row.judge = result.verdict.reason;
    rows.push_back(row);
  }
}

void write_all(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) ::_exit(3);
    done += static_cast<std::size_t>(n);
  }
}

// A worker: runs its subjects and sends each one's rows as CSV lines, then "end".
[[noreturn]] void worker(const StudyConfig& config, const std::vector<int>& subjects, int fd) {
  try {
    for (int index : subjects) {
      std::string text;
      for (const auto& row : run_subject(config, index)) text += format_row(row) + "\n";
      write_all(fd, text + "done " + std::to_string(index) + "\n");
    }
  } catch (const std::exception& error) {
    write_all(fd, std::string("error ") + error.what() + "\n");
    ::_exit(1);
  }
  ::close(fd);
  ::_exit(0);
}

struct Worker {
  pid_t pid = -1;
  int fd = -1;          // the read end of its pipe; -1 once it has closed
  std::string pending;  // a line not yet complete
};

// Forks a worker for `share`; the child closes the pipes of the workers before it.
Worker spawn_worker(const StudyConfig& config, const std::vector<int>& share,
                    const std::vector<Worker>& before) {
  int fds[2];
  if (::pipe(fds) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    ::close(fds[0]);
    for (const auto& w : before) ::close(w.fd);
    worker(config, share, fds[1]);
  }
  ::close(fds[1]);
  return {pid, fds[0], {}};
}

// What the workers have sent: their rows, how many subjects are done, a failure.
struct Collector {
  std::function<void(int, int)> progress;
  int total = 0;
  int done = 0;
  std::vector<TrialRow> rows;
  std::string failure;

  void line(const std::string& text) {
    if (text.rfind("done ", 0) == 0) {
      if (progress) progress(++done, total);
    } else if (text.rfind("error ", 0) == 0) {
      failure = text.substr(6);
    } else {
      rows.push_back(parse_row(text, "worker"));
    }
  }
};

// Reads what one worker has written; closes it at the end of its output.
void drain(Worker& w, Collector& collector) {
  char buffer[65536];
  const ssize_t n = ::read(w.fd, buffer, sizeof buffer);
  if (n <= 0) {
    ::close(w.fd);
    w.fd = -1;
    return;
  }
  w.pending.append(buffer, static_cast<std::size_t>(n));
  for (auto end = w.pending.find('\n'); end != std::string::npos; end = w.pending.find('\n')) {
    collector.line(w.pending.substr(0, end));
    w.pending.erase(0, end + 1);
  }
}

}  // namespace

const char* set_choice_name(SetChoice sets) {
  return sets == SetChoice::kNatural ? "natural" : sets == SetChoice::kUnnatural ? "unnatural" : "both";
}

bool parse_set_choice(const std::string& text, SetChoice& sets) {
  if (text == "natural")
    sets = SetChoice::kNatural;
  else if (text == "unnatural")
    sets = SetChoice::kUnnatural;
  else if (text == "both")
    sets = SetChoice::kBoth;
  else
    return false;
  return true;
}

std::vector<std::string> set_order(const StudyConfig& config, int index) {
  if (config.sets == SetChoice::kNatural) return {"natural"};
  if (config.sets == SetChoice::kUnnatural) return {"unnatural"};
  if (index % 2 == 0) return {"natural", "unnatural"};
  return {"unnatural", "natural"};
}

std::uint64_t subject_seed(const StudyConfig& config, int index) {
  return derive_seed(config.seed, static_cast<std::uint64_t>(index));
}

void check_configs(const StudyConfig& config) {
  for (const char* file : {"natural.yaml", "natural-training.yaml", "unnatural.yaml"})
    us_of_actions(load(config, file));
}

std::vector<TrialRow> run_subject(const StudyConfig& config, int index) {
  Subject subject(config.parameters, subject_seed(config, index));
  std::vector<TrialRow> rows;
  if (config.finding) run_finding(config, index, subject, rows);
  if (config.training) run_training(config, index, subject, rows);
  return rows;
}

std::vector<int> shard_subjects(int subjects, int shard, int shards) {
  std::vector<int> mine;
  for (int i = shard - 1; i < subjects; i += shards) mine.push_back(i);
  return mine;
}

std::vector<TrialRow> run_subjects(const StudyConfig& config, const std::vector<int>& subjects, int workers,
                                   const std::function<void(int, int)>& progress) {
  workers = std::max(1, std::min<int>(workers, static_cast<int>(subjects.size())));
  std::vector<Worker> pool;
  for (int w = 0; w < workers; ++w) {
    std::vector<int> share;
    for (std::size_t i = static_cast<std::size_t>(w); i < subjects.size();
         i += static_cast<std::size_t>(workers)) {
      share.push_back(subjects[i]);
    }
    pool.push_back(spawn_worker(config, share, pool));
  }
  Collector collector;
  collector.progress = progress;
  collector.total = static_cast<int>(subjects.size());
  if (progress) progress(0, collector.total);
  while (std::any_of(pool.begin(), pool.end(), [](const Worker& w) { return w.fd >= 0; })) {
    std::vector<pollfd> polls;
    for (const auto& w : pool) polls.push_back({w.fd, POLLIN, 0});
    if (::poll(polls.data(), polls.size(), -1) < 0 && errno != EINTR) break;
    for (std::size_t i = 0; i < pool.size(); ++i) {
      if (pool[i].fd >= 0 && (polls[i].revents & (POLLIN | POLLHUP | POLLERR))) drain(pool[i], collector);
    }
  }
  for (const auto& w : pool) {
    int status = 0;
    ::waitpid(w.pid, &status, 0);
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    if (collector.failure.empty() && !ok) collector.failure = "a worker process failed";
  }
  if (!collector.failure.empty()) throw std::runtime_error(collector.failure);
  sort_rows(collector.rows);
  return collector.rows;
}

}  // namespace klopfdog::study
