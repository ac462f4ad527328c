#include "klopfdog/study/study.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdlib>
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

// Writes all of `text`; false when the other end is gone.
bool write_all(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

// The next subject index the parent sent, or -1 once it closed the pipe (no more).
int next_subject(int fd) {
  std::string text;
  char c = 0;
  for (;;) {
    const ssize_t n = ::read(fd, &c, 1);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return -1;
    if (c == '\n') return std::stoi(text);
    text += c;
  }
}

// A worker: sent one subject index at a time on `in`, it answers each on `out` with
// the subject's rows as CSV lines, then "done INDEX"; the parent's answer to that is
// the next index. It ends when the parent closes `in` (no subjects left).
[[noreturn]] void worker(const StudyConfig& config, int in, int out) {
  try {
    for (int index = next_subject(in); index >= 0; index = next_subject(in)) {
      std::string text;
      for (const auto& row : run_subject(config, index)) text += format_row(row) + "\n";
      if (!write_all(out, text + "done " + std::to_string(index) + "\n")) ::_exit(3);
    }
  } catch (const std::exception& error) {
    write_all(out, std::string("error ") + error.what() + "\n");
    ::_exit(1);
  }
  ::_exit(0);
}

struct Worker {
  pid_t pid = -1;
  int from = -1;               // the read end of its results; -1 once it has closed
  int to = -1;                 // the write end of its requests; -1 once told there is no more
  std::string pending;         // a line not yet complete
  std::vector<TrialRow> rows;  // of the subject it is running
};

// Forks a worker; the child closes the pipes of the workers before it, so that each
// worker sees the end of its own requests when the parent closes them. A worker dies
// with the parent (a kill, an scancel): a resumed study must not race orphans.
Worker spawn_worker(const StudyConfig& config, const std::vector<Worker>& before) {
  int results[2], requests[2];
  if (::pipe2(results, O_CLOEXEC) != 0 || ::pipe2(requests, O_CLOEXEC) != 0)
    throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(4);
    ::signal(SIGPIPE, SIG_DFL);  // as klopfdog brain processes it starts expect
    ::close(results[0]);
    ::close(requests[1]);
    for (const auto& w : before) {
      if (w.from >= 0) ::close(w.from);
      if (w.to >= 0) ::close(w.to);
    }
    worker(config, requests[0], results[1]);
  }
  ::close(results[1]);
  ::close(requests[0]);
  return {pid, results[0], requests[1], {}, {}};
}

// Hands the subjects out one at a time, to whichever worker asks next, and passes
// each finished subject's rows on.
struct Dispatcher {
  const std::vector<int>& subjects;
  const SubjectDone& on_subject;
  std::size_t next = 0;
  std::string failure;

  // Sends the worker its next subject, or closes its requests when none is left.
  void give(Worker& w) {
    if (w.to < 0) return;
    if (failure.empty() && next < subjects.size() && write_all(w.to, std::to_string(subjects[next]) + "\n")) {
      ++next;
      return;
    }
    ::close(w.to);
    w.to = -1;
  }

  void line(Worker& w, const std::string& text) {
    if (text.rfind("done ", 0) == 0) {
      on_subject(std::stoi(text.substr(5)), w.rows);
      w.rows.clear();
      give(w);
    } else if (text.rfind("error ", 0) == 0) {
      failure = text.substr(6);
    } else {
      w.rows.push_back(parse_row(text, "worker"));
    }
  }

  // Reads what one worker has written; closes it at the end of its output.
  void drain(Worker& w) {
    char buffer[65536];
    const ssize_t n = ::read(w.from, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) return;
    if (n <= 0) {
      ::close(w.from);
      w.from = -1;
      if (w.to >= 0) ::close(w.to);
      w.to = -1;
      return;
    }
    w.pending.append(buffer, static_cast<std::size_t>(n));
    for (auto end = w.pending.find('\n'); end != std::string::npos; end = w.pending.find('\n')) {
      line(w, w.pending.substr(0, end));
      w.pending.erase(0, end + 1);
    }
  }
};

// Writing to a worker that died must fail with EPIPE, not end this process.
class IgnoreSigpipe {
 public:
  IgnoreSigpipe() {
    struct sigaction ignore {};
    ignore.sa_handler = SIG_IGN;
    ::sigaction(SIGPIPE, &ignore, &saved_);
  }
  ~IgnoreSigpipe() { ::sigaction(SIGPIPE, &saved_, nullptr); }
  IgnoreSigpipe(const IgnoreSigpipe&) = delete;
  IgnoreSigpipe& operator=(const IgnoreSigpipe&) = delete;

 private:
  struct sigaction saved_ {};
};

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (auto end = text.find(separator); end != std::string::npos; end = text.find(separator, start)) {
    parts.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  parts.push_back(text.substr(start));
  return parts;
}

// The parameters' key=value items, one a field, so each one differing is named.
std::string split_parameters(const std::string& field) {
  std::string items = field.substr(std::string("parameters=").size());
  std::replace(items.begin(), items.end(), ';', '\t');
  return items;
}

// "seed=11 there, seed=12 now" for each option (each subject parameter) that differs.
std::string differences(const std::string& there, const std::string& now) {
  const auto a = split(there, '\t'), b = split(now, '\t');
  std::string text;
  for (std::size_t i = 0; i < std::max(a.size(), b.size()); ++i) {
    const auto x = i < a.size() ? a[i] : "", y = i < b.size() ? b[i] : "";
    if (x == y) continue;
    if (x.rfind("parameters=", 0) == 0 && y.rfind("parameters=", 0) == 0 && x.find(';') != std::string::npos)
      return text + differences(split_parameters(x), split_parameters(y));
    text += (text.empty() ? "" : "; ") + x + " there, " + y + " now";
  }
  return text;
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

void run_each_subject(const StudyConfig& config, const std::vector<int>& subjects, int workers,
                      const SubjectDone& on_subject) {
  if (subjects.empty()) return;
  const IgnoreSigpipe ignore_sigpipe;
  workers = std::max(1, std::min<int>(workers, static_cast<int>(subjects.size())));
  std::vector<Worker> pool;
  for (int w = 0; w < workers; ++w) pool.push_back(spawn_worker(config, pool));
  Dispatcher dispatcher{subjects, on_subject, 0, {}};
  for (auto& w : pool) dispatcher.give(w);
  while (std::any_of(pool.begin(), pool.end(), [](const Worker& w) { return w.from >= 0; })) {
    std::vector<pollfd> polls;
    for (const auto& w : pool) polls.push_back({w.from, POLLIN, 0});
    if (::poll(polls.data(), polls.size(), -1) < 0 && errno != EINTR) break;
    for (std::size_t i = 0; i < pool.size(); ++i) {
      if (pool[i].from >= 0 && (polls[i].revents & (POLLIN | POLLHUP | POLLERR))) dispatcher.drain(pool[i]);
      if (!dispatcher.failure.empty()) dispatcher.give(pool[i]);  // no more work once one failed
    }
  }
  for (const auto& w : pool) {
    int status = 0;
    ::waitpid(w.pid, &status, 0);
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    if (dispatcher.failure.empty() && !ok) dispatcher.failure = "a worker process failed";
  }
  if (!dispatcher.failure.empty()) throw std::runtime_error(dispatcher.failure);
}

std::vector<TrialRow> run_subjects(const StudyConfig& config, const std::vector<int>& subjects, int workers,
                                   const std::function<void(int, int)>& progress) {
  std::vector<TrialRow> rows;
  const int total = static_cast<int>(subjects.size());
  int done = 0;
  if (progress) progress(0, total);
  run_each_subject(config, subjects, workers, [&](int, const std::vector<TrialRow>& subject_rows) {
    rows.insert(rows.end(), subject_rows.begin(), subject_rows.end());
    if (progress) progress(++done, total);
  });
  sort_rows(rows);
  return rows;
}

std::string journal_header(const StudyConfig& config, const std::string& shard) {
  return "klopfdog experiment progress 1\tversion=" + config.version +
         "\tseed=" + std::to_string(config.seed) + "\tsubjects=" + std::to_string(config.subjects) +
         "\tset=" + set_choice_name(config.sets) + "\tphases=" +
         (config.finding && config.training ? "both"
          : config.finding                  ? "finding"
                                            : "training") +
         "\tshard=" + (shard.empty() ? "1/1" : shard) + "\tconfig_dir=" + config.config_dir +
         "\tparameters=" + config.parameters.describe();
}

JournalContents read_journal(const std::string& path, const std::string& header) {
  JournalContents contents;
  std::ifstream in(path, std::ios::binary);
  std::string line;
  // A line without its newline was being written when the run ended: not part of it.
  if (!std::getline(in, line) || in.eof()) return contents;
  if (line != header)
    throw JournalMismatch(path + " was made with other options (" + differences(line, header) +
                          "); run without --resume to start the study over");
  contents.found = true;
  std::size_t offset = line.size() + 1;
  contents.valid_bytes = offset;
  std::vector<TrialRow> pending;
  while (std::getline(in, line) && !in.eof()) {
    offset += line.size() + 1;
    if (line.rfind("done ", 0) != 0) {
      try {
        pending.push_back(parse_row(line, path));
      } catch (const TableError&) {
        break;  // cut short: this subject and any after it are run again
      }
      continue;
    }
    const auto fields = split(line, ' ');
    if (fields.size() != 3) break;
    const int index = std::atoi(fields[1].c_str());
    const bool whole =
        std::to_string(pending.size()) == fields[2] &&
        std::all_of(pending.begin(), pending.end(), [&](const TrialRow& r) { return r.subject == index; });
    if (!whole || std::find(contents.done.begin(), contents.done.end(), index) != contents.done.end()) break;
    contents.rows.insert(contents.rows.end(), pending.begin(), pending.end());
    contents.done.push_back(index);
    contents.valid_bytes = offset;
    pending.clear();
  }
  return contents;
}

JournalWriter::JournalWriter(const std::string& path, const std::string& header, const JournalContents& kept)
    : path_(path) {
  fd_ = kept.found ? ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC)
                   : ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
  const bool ok = kept.found ? ::ftruncate(fd_, static_cast<off_t>(kept.valid_bytes)) == 0
                             : write_all(fd_, header + "\n");
  if (!ok) throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
}

JournalWriter::~JournalWriter() {
  if (fd_ >= 0) ::close(fd_);
}

void JournalWriter::append(int index, const std::vector<TrialRow>& rows) {
  std::string text;
  for (const auto& row : rows) text += format_row(row) + "\n";
  text += "done " + std::to_string(index) + " " + std::to_string(rows.size()) + "\n";
  if (!write_all(fd_, text)) throw std::runtime_error("cannot write " + path_ + ": " + std::strerror(errno));
}

void JournalWriter::remove() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  std::filesystem::remove(path_);
}

}  // namespace klopfdog::study
