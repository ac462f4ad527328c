// Small helpers shared by the klopfdog commands: argument reading and the exit
// codes every command uses.
#pragma once

#include <csignal>
#include <functional>
#include <string>
#include <vector>

namespace klopfdog::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;  // a bad config, CSV or argument: nothing ran

class Arguments {
 public:
  Arguments(int argc, char** argv);
  bool flag(const std::string& name);                                        // --name
  std::string option(const std::string& name, const std::string& fallback);  // --name VALUE
  std::vector<std::string> positional();  // what is left, in order; unknown --flags fail
  const std::string& program() const { return program_; }

 private:
  std::string program_;
  std::vector<std::string> words_;
};

class UsageError : public std::exception {
 public:
  explicit UsageError(std::string message) : message_(std::move(message)) {}
  const char* what() const noexcept override { return message_.c_str(); }

 private:
  std::string message_;
};

// SIGINT and SIGTERM ask a long-running command to stop: it finishes the step it is
// in and ends cleanly (logs closed, weights saved), as Ctrl-C and a service manager expect.
void stop_on_signals() noexcept;
// Set once SIGINT or SIGTERM arrived after stop_on_signals().
extern volatile std::sig_atomic_t stop_requested;

// What a command does once its arguments and inputs have been read.
using Job = std::function<int()>;

// The main() of every command, so that all of them exit alike (README "Commands"):
// `--help` prints `usage` (exit 0). `prepare` reads the arguments and every input
// and returns the job; whatever it throws is bad input: the message goes to stderr
// (with the usage for a UsageError or a bad number) and the exit is 2, nothing having
// run. Whatever the job throws is a failure at run time: the message, exit 1.
int run_command(const char* name, const std::string& usage, int argc, char** argv,
                const std::function<Job(Arguments&)>& prepare);

}  // namespace klopfdog::cli
