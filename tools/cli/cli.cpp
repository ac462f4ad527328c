#include "cli.hpp"

#include <cstdio>
#include <stdexcept>

namespace klopfdog::cli {

volatile std::sig_atomic_t stop_requested = 0;

void stop_on_signals() noexcept {
  const auto request_stop = [](int) { stop_requested = 1; };
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
}

Arguments::Arguments(int argc, char** argv) : program_(argc > 0 ? argv[0] : "klopfdog") {
  for (int i = 1; i < argc; ++i) words_.emplace_back(argv[i]);
}

bool Arguments::flag(const std::string& name) {
  for (auto it = words_.begin(); it != words_.end(); ++it) {
    if (*it == "--" + name) {
      words_.erase(it);
      return true;
    }
  }
  return false;
}

std::string Arguments::option(const std::string& name, const std::string& fallback) {
  for (auto it = words_.begin(); it != words_.end(); ++it) {
    if (*it == "--" + name) {
      if (it + 1 == words_.end()) throw UsageError("--" + name + " needs a value");
      std::string value = *(it + 1);
      words_.erase(it, it + 2);
      return value;
    }
    if (it->rfind("--" + name + "=", 0) == 0) {
      std::string value = it->substr(name.size() + 3);
      words_.erase(it);
      return value;
    }
  }
  return fallback;
}

std::vector<std::string> Arguments::positional() {
  for (const auto& word : words_) {
    if (word.rfind("--", 0) == 0) throw UsageError("unknown option " + word);
  }
  return words_;
}

namespace {

int bad_input(const char* name, const std::string& problem, const std::string* usage) {
  std::fprintf(stderr, "%s: %s\n%s", name, problem.c_str(), usage ? usage->c_str() : "");
  return kExitBadInput;
}

// std::stoi and its kin name themselves only: say what was wrong.
bool is_bad_number(const std::logic_error& error) { return std::string(error.what()).rfind("sto", 0) == 0; }

}  // namespace

int run_command(const char* name, const std::string& usage, int argc, char** argv,
                const std::function<Job(Arguments&)>& prepare) {
  Arguments args(argc, argv);
  Job job;
  try {
    if (args.flag("help")) {
      std::fputs(usage.c_str(), stdout);
      return kExitOk;
    }
    job = prepare(args);
  } catch (const UsageError& error) {
    return bad_input(name, error.what(), &usage);
  } catch (const std::invalid_argument& error) {
    if (is_bad_number(error))
      return bad_input(name, std::string("a number was expected (") + error.what() + ")", &usage);
    return bad_input(name, error.what(), nullptr);
  } catch (const std::out_of_range& error) {
    if (is_bad_number(error))
      return bad_input(name, std::string("a number is out of range (") + error.what() + ")", &usage);
    return bad_input(name, error.what(), nullptr);
  } catch (const std::exception& error) {
    return bad_input(name, error.what(), nullptr);
  }
  try {
    return job ? job() : kExitOk;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "%s: %s\n", name, error.what());
    return kExitFailure;
  }
}

}  // namespace klopfdog::cli
