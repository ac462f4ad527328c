// `klopfdog COMMAND ...` runs the executable klopfdog-COMMAND that sits beside
// this one, so that each command links only the libraries it needs.
#include <unistd.h>

#include <climits>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace {

const char* const kCommands[][2] = {
    {"experiment",
     "virtual subjects train the simulated dog through the paper's two phases; CSV, plots, report"},
    {"merge", "combine the trial CSVs of experiment shards into one report"},
    {"teach", "train the simulated dog yourself from the keyboard"},
    {"web", "the study online: participants train the simulated dog from a web page"},
    {"study-console", "the experimenter's console for people training a real or emulated dog"},
    {"study-report", "the study's report from the LCM logs of teach --study, study-console or web sessions"},
    {"plot-brain", "plot a session's stimuli, activities, weights and actions"},
    {"brain", "the remote brain: the learning core on the LCM channels"},
    {"body",
     "a body on the LCM channels: the simulated dog (--backend sim) or a real ERS-7 (--backend ers7)"},
    {"sim", "run the simulated dog headless through timed actions; save pictures"},
    {"ers7-emulator", "a memory stick's OPEN-R objects driving the simulated dog"},
    {"calibrate-ball", "fit the ball's colour range from a captured camera frame"},
    {"protocol", "run a conditioning protocol (CSV) through the core and print a trace"},
    {"demo", "train the learning core alone, headless, as a person would"},
};

std::string own_directory() {
  char path[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", path, sizeof path - 1);
  if (n <= 0) return ".";
  path[n] = '\0';
  std::string text(path);
  return text.substr(0, text.rfind('/'));
}

int usage(std::FILE* out, int code) {
  std::fprintf(out,
               "klopfdog %s: train a pet robot like a dog\n\nusage: klopfdog COMMAND [ARGS]\n\ncommands:\n",
               KLOPFDOG_VERSION);
  for (const auto& command : kCommands) std::fprintf(out, "  %-15s %s\n", command[0], command[1]);
  std::fprintf(out, "\n`klopfdog COMMAND --help` describes a command.\n");
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage(stderr, 2);
  const std::string command = argv[1];
  if (command == "--help" || command == "-h" || command == "help") return usage(stdout, 0);
  if (command == "--version") {
    std::printf("klopfdog %s\n", KLOPFDOG_VERSION);
    return 0;
  }
  if (command.find('/') != std::string::npos || command.empty()) return usage(stderr, 2);
  const std::string program = own_directory() + "/klopfdog-" + command;
  if (::access(program.c_str(), X_OK) != 0) {
    std::fprintf(stderr, "klopfdog: unknown command '%s'\n\n", command.c_str());
    return usage(stderr, 2);
  }
  std::vector<char*> args;
  args.push_back(const_cast<char*>(program.c_str()));
  for (int i = 2; i < argc; ++i) args.push_back(argv[i]);
  args.push_back(nullptr);
  ::execv(program.c_str(), args.data());
  std::fprintf(stderr, "klopfdog: cannot run %s: %s\n", program.c_str(), std::strerror(errno));
  return 1;
}
