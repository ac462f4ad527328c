// The round trip from a sensor frame on the (emulated) dog to its action command back at
// the dog, measured by the dog itself (KlopfBody's link stamps the frame when the object
// hands it over and the command when it arrives, docs/protocol.md):
//   BM_FullChainRoundTrip  the real processes: klopfdog ers7-emulator (camera at its
//                          default), klopfdog body --backend ers7 and klopfdog brain over
//                          LCM: dog -> TCP -> body -> LCM -> brain -> LCM -> body -> TCP -> dog
//   BM_RawLinkRoundTrip    the link alone: the emulator and an Ers7Body in this process that
//                          answers every third frame (as often as the brain) at once
// Each reports the commands measured, the median, p99 and max round trip (ms), and beside
// them how late the emulator's 32 ms cycles started (median, p99, worst), as the emulator
// prints them, and the load average over the run.
//
//   bench_round_trip --seconds S   each benchmark runs the chain for S seconds of the
//     emulator (default 5: a smoke run; the figure wants 300 or more: thousands of commands)
//   --keep-cores-awake   a spinning thread of the lowest priority (SCHED_IDLE) on each core
//     for the run: any other thread takes its core at once, so it costs the chain nothing,
//     but no core halts. On a virtual machine, a thread woken on a halted virtual CPU waits
//     until the host runs that CPU again (0.5-4 ms at times here); on bare metal the same
//     is done by holding /dev/cpu_dma_latency at 0, as cyclictest does. docs/protocol.md.
#include <benchmark/benchmark.h>
#include <pthread.h>
#include <sched.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <optional>
#include <random>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "klopfdog/ers7_link/ers7_body.hpp"

extern char** environ;

namespace {

using namespace klopfdog;
using Clock = std::chrono::steady_clock;

double g_seconds = 5.0;
bool g_keep_cores_awake = false;
bool g_failed = false;  // a benchmark could not measure: the run fails (a test must be able to)

void fail(benchmark::State& state, const char* why) {
  g_failed = true;
  state.SkipWithError(why);
}

std::string own_directory() {
  char path[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", path, sizeof path - 1);
  path[n > 0 ? n : 0] = '\0';
  const std::string text(path);
  return text.substr(0, text.rfind('/'));
}

// A child process, optionally with its standard output on a pipe; SIGTERM at the end.
class Process {
 public:
  explicit Process(std::vector<std::string> args, bool capture = false) {
    int out[2] = {-1, -1};
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    if (capture && ::pipe(out) == 0) {
      posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
      posix_spawn_file_actions_addclose(&actions, out[0]);
    }
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    if (posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
    if (out[1] >= 0) ::close(out[1]);
    out_ = out[0];
  }
  ~Process() {
    if (pid_ > 0) {
      ::kill(pid_, SIGTERM);
      ::waitpid(pid_, nullptr, 0);
    }
    if (out_ >= 0) ::close(out_);
  }
  bool started() const { return pid_ > 0; }
  // The next line of its output; nullopt at its end.
  std::optional<std::string> line() {
    while (true) {
      if (const auto end = pending_.find('\n'); end != std::string::npos) {
        std::string text = pending_.substr(0, end);
        pending_.erase(0, end + 1);
        return text;
      }
      char buffer[4096];
      const ssize_t n = out_ < 0 ? 0 : ::read(out_, buffer, sizeof buffer);
      if (n <= 0) return std::nullopt;
      pending_.append(buffer, static_cast<std::size_t>(n));
    }
  }
  // Waits for it to end by itself.
  void wait() {
    if (pid_ > 0) ::waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }

 private:
  pid_t pid_ = -1;
  int out_ = -1;
  std::string pending_;
};

double load_average() {
  double load = 0.0;
  std::ifstream("/proc/loadavg") >> load;
  return load;
}

struct KeyFile {
  KeyFile() {
    std::random_device device;
    char name[] = "/tmp/bench-round-trip-key-XXXXXX";
    const int fd = ::mkstemp(name);
    if (fd >= 0) ::close(fd);
    path = name;
    std::string hex;
    for (int i = 0; i < 32; ++i) {
      const auto byte = static_cast<std::uint8_t>(device());
      key.push_back(byte);
      char two[3];
      std::snprintf(two, sizeof two, "%02x", byte);
      hex += two;
    }
    std::ofstream(path) << hex << "\n";
  }
  ~KeyFile() { std::remove(path.c_str()); }
  std::string path;
  std::vector<std::uint8_t> key;
};

// The emulator, its port, and at the end what it printed of the round trips and its cycles.
class Emulator {
 public:
  explicit Emulator(const KeyFile& key)
      : process_({own_directory() + "/klopfdog-ers7-emulator", "--port", "0", "--key-file", key.path,
                  "--ball", "0.4", "--seconds", std::to_string(g_seconds)},
                 true) {
    static const std::regex listening(R"(listening on 127\.0\.0\.1:(\d+))");
    for (auto text = process_.line(); text; text = process_.line()) {
      std::smatch m;
      if (std::regex_search(*text, m, listening)) {
        port_ = std::stoi(m[1].str());
        break;
      }
    }
  }
  int port() const { return port_; }

  // Reads its output to its end (it stops after --seconds) and reports what it measured.
  bool report(benchmark::State& state, const char* what, double load_before) {
    static const std::regex round_trip(
        R"(round trip: (\d+) commands, min ([\d.]+) ms, median ([\d.]+) ms, p99 ([\d.]+) ms, max ([\d.]+) ms)");
    static const std::regex lateness(
        R"(cycles (\d+), start lateness .*: median ([\d.]+) ms, p99 ([\d.]+) ms, worst ([\d.]+) ms)");
    std::string trip_line, late_line;  // the last of each (a match refers into its line)
    for (auto text = process_.line(); text; text = process_.line()) {
      if (std::regex_search(*text, round_trip)) trip_line = *text;
      if (std::regex_search(*text, lateness)) late_line = *text;
    }
    std::smatch trip, late;
    const bool have_trip = std::regex_search(trip_line, trip, round_trip);
    const bool have_late = std::regex_search(late_line, late, lateness);
    process_.wait();
    if (!have_trip || !have_late) {
      fail(state, "the emulator printed no round trips or no cycle lateness");
      return false;
    }
    const double load_after = load_average();
    const auto number = [](const std::smatch& m, int i) { return std::stod(m[i].str()); };
    state.counters["commands"] = number(trip, 1);
    state.counters["median_ms"] = number(trip, 3);
    state.counters["p99_ms"] = number(trip, 4);
    state.counters["max_ms"] = number(trip, 5);
    state.counters["late_median_ms"] = number(late, 2);
    state.counters["late_p99_ms"] = number(late, 3);
    state.counters["late_worst_ms"] = number(late, 4);
    state.counters["load"] = (load_before + load_after) / 2.0;
    std::printf(
        "%s, %.0f s: %s commands, round trip min %s ms, median %s ms, p99 %s ms, max %s ms; emulator cycle "
        "start lateness (%s cycles) median %s ms, p99 %s ms, worst %s ms; load average %.2f .. %.2f\n",
        what, g_seconds, trip[1].str().c_str(), trip[2].str().c_str(), trip[3].str().c_str(),
        trip[4].str().c_str(), trip[5].str().c_str(), late[1].str().c_str(), late[2].str().c_str(),
        late[3].str().c_str(), late[4].str().c_str(), load_before, load_after);
    std::fflush(stdout);
    return true;
  }

 private:
  Process process_;
  int port_ = -1;
};

// With --keep-cores-awake: one SCHED_IDLE spinner pinned to each core while it lives.
class CoresKeptAwake {
 public:
  CoresKeptAwake() {
    if (!g_keep_cores_awake) return;
    // The cores this process may run on, which need not be 0..N-1 (a container's cpuset).
    cpu_set_t allowed;
    if (sched_getaffinity(0, sizeof allowed, &allowed) != 0) {
      failed_ = true;
      return;
    }
    for (int core = 0; core < CPU_SETSIZE; ++core) {
      if (!CPU_ISSET(core, &allowed)) continue;
      spinners_.emplace_back([this, core] {
        cpu_set_t set;
        CPU_ZERO(&set);
        CPU_SET(core, &set);
        const sched_param lowest{};
        if (pthread_setaffinity_np(pthread_self(), sizeof set, &set) != 0 ||
            pthread_setschedparam(pthread_self(), SCHED_IDLE, &lowest) != 0) {
          failed_ = true;
          return;
        }
        while (!stop_.load(std::memory_order_relaxed)) {
        }
      });
    }
  }
  ~CoresKeptAwake() {
    stop_ = true;
    for (auto& spinner : spinners_) spinner.join();
  }
  bool failed() const { return failed_; }

 private:
  std::atomic<bool> stop_{false}, failed_{false};
  std::vector<std::thread> spinners_;
};

// An LCM URL of this run's own, so that concurrent runs (other benchmarks, tests) do not mix.
std::string own_lcm_url() {
  return "udpm://239.255.76.67:" + std::to_string(7800 + ::getpid() % 150) + "?ttl=0";
}

void BM_FullChainRoundTrip(benchmark::State& state) {
  for (auto _ : state) {
    const double load_before = load_average();
    const CoresKeptAwake awake;
    const KeyFile key;
    Emulator emulator(key);
    if (emulator.port() < 0) return fail(state, "the emulator did not listen");
    const std::string url = own_lcm_url();
    Process brain({own_directory() + "/klopfdog-brain", "--config",
                   KLOPFDOG_CONFIG_DIR "/natural-training.yaml", "--lcm-url", url});
    Process body({own_directory() + "/klopfdog-body", "--backend", "ers7", "--robot",
                  "127.0.0.1:" + std::to_string(emulator.port()), "--key-file", key.path, "--lcm-url", url});
    if (!brain.started() || !body.started()) return fail(state, "cannot start the brain or the body");
    emulator.report(state,
                    g_keep_cores_awake ? "full chain (dog, body, brain), cores kept awake"
                                       : "full chain (dog, body, brain)",
                    load_before);
    if (awake.failed()) return fail(state, "cannot keep the cores awake (SCHED_IDLE on each core refused)");
  }
}
BENCHMARK(BM_FullChainRoundTrip)->Iterations(1)->Unit(benchmark::kSecond);

void BM_RawLinkRoundTrip(benchmark::State& state) {
  for (auto _ : state) {
    const double load_before = load_average();
    const CoresKeptAwake awake;
    const KeyFile key;
    Emulator emulator(key);
    if (emulator.port() < 0) return fail(state, "the emulator did not listen");
    ers7_link::Ers7BodyConfig config;
    config.host = "127.0.0.1";
    config.port = emulator.port();
    config.key = key.key;
    ers7_link::Ers7Body body(config);  // the camera at the PC's default, as the body process asks
    hal::Result result = body.configure();
    if (result.ok()) result = body.start();
    if (!result.ok()) return fail(state, result.reason.c_str());
    std::atomic<bool> running{true};
    std::thread pc([&] {
      hal::SensorUpdate frame;
      for (long n = 0; running;) {
        if (!body.wait_for_update(std::chrono::milliseconds(100))) continue;
        while (body.read_update(frame)) {
          if (++n % 3 == 0) body.command(actions::kNone);  // nothing to do: the dog ignores it
        }
      }
    });
    emulator.report(
        state, g_keep_cores_awake ? "raw link (dog, Ers7Body), cores kept awake" : "raw link (dog, Ers7Body)",
        load_before);
    running = false;
    pc.join();
    if (awake.failed()) return fail(state, "cannot keep the cores awake (SCHED_IDLE on each core refused)");
    if (const hal::Result result = body.shutdown(); !result.ok()) return fail(state, result.reason.c_str());
  }
}
BENCHMARK(BM_RawLinkRoundTrip)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace

int main(int argc, char** argv) {
  std::vector<char*> rest;
  for (int i = 0; i < argc; ++i) {
    if (std::strcmp(argv[i], "--seconds") == 0 && i + 1 < argc) {
      g_seconds = std::atof(argv[++i]);
      if (!(g_seconds >= 2.0 && g_seconds <= 86400.0)) {
        std::fprintf(stderr, "bench_round_trip: --seconds must be from 2 to 86400\n");
        return 2;
      }
      continue;
    }
    if (std::strcmp(argv[i], "--keep-cores-awake") == 0) {
      g_keep_cores_awake = true;
      continue;
    }
    rest.push_back(argv[i]);
  }
  int count = static_cast<int>(rest.size());
  benchmark::Initialize(&count, rest.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return g_failed ? 1 : 0;
}
