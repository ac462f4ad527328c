// Round trips on loopback LCM, side by side in one run:
//   BM_RawLcmPingPong  raw bytes the size of a sensor frame, echoed by another process
//   BM_BrainRoundTrip  a sensor frame to the real `klopfdog brain` process and its
//                      action command back (every frame is a brain step here)
// Each reports the median and the 99th percentile of the round trip in µs; the brain
// benchmark also reports the brain process's peak resident memory.
//
//   bench_bridge_roundtrip --soak SECONDS   a soak instead (not a CI test): frames at the
//     full 32 ms rate of wall-clock time to a real brain for SECONDS, printing both
//     processes' anonymous resident memory every minute; fails when either grew over the
//     second half of the run.
#include <benchmark/benchmark.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <climits>
#include <cstring>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "klopfdog/bridge/channels.hpp"
#include "klopfdog/bridge/inbox.hpp"
#include "klopfdog/bridge/publisher.hpp"
#include "klopfdog/robot/stimuli.hpp"

extern char** environ;

namespace {

using namespace klopfdog;
using Clock = std::chrono::steady_clock;

const std::string kRawUrl = "udpm://239.255.76.67:7791?ttl=0";
const std::string kBrainUrl = "udpm://239.255.76.67:7792?ttl=0";

std::string own_directory() {
  char path[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", path, sizeof path - 1);
  path[n > 0 ? n : 0] = '\0';
  std::string text(path);
  return text.substr(0, text.rfind('/'));
}

class Process {
 public:
  explicit Process(std::vector<std::string> args) {
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    if (posix_spawn(&pid_, argv[0], nullptr, nullptr, argv.data(), environ) != 0) pid_ = -1;
  }
  ~Process() {
    if (pid_ <= 0) return;
    ::kill(pid_, SIGTERM);
    int status = 0;
    ::waitpid(pid_, &status, 0);
  }
  pid_t pid() const { return pid_; }

 private:
  pid_t pid_ = -1;
};

// The other end of the raw ping-pong: republishes every PING's bytes on PONG.
volatile sig_atomic_t echo_stop = 0;
int run_echo(const std::string& url) {
  ::signal(SIGTERM, [](int) { echo_stop = 1; });
  bridge::LcmTransport transport(url);
  lcm_subscribe(
      transport.lcm(), "PING",
      [](const lcm_recv_buf_t* buffer, const char*, void* lcm) {
        lcm_publish(static_cast<lcm_t*>(lcm), "PONG", buffer->data, buffer->data_size);
      },
      transport.lcm());
  while (!echo_stop) transport.handle(100);
  return 0;
}

lcmt_sensor_frame frame_at(std::int64_t n) {
  lcmt_sensor_frame frame;
  bridge::prepare(frame);
  frame.utime = n * 96000;  // one brain step per frame
  frame.frame_number = n * 12;
  frame.sample_count = 4;
  for (auto& sample : frame.samples) {
    sample.chest_distance = 0.9;
    sample.head_near_distance = 0.5;
    sample.head_far_distance = 1.5;
  }
  frame.stimuli[2] = (n / 10) % 2 ? 1.0 : 0.0;  // back_front toggles: the brain learns and publishes events
  return frame;
}

int sensor_frame_size() { return frame_at(0).getEncodedSize(); }

void report(benchmark::State& state, std::vector<double>& round_trips_us) {
  if (round_trips_us.empty()) return;
  std::sort(round_trips_us.begin(), round_trips_us.end());
  const auto at = [&](double q) {
    return round_trips_us[static_cast<std::size_t>(q * static_cast<double>(round_trips_us.size() - 1))];
  };
  state.counters["median_us"] = at(0.5);
  state.counters["p99_us"] = at(0.99);
  state.counters["bytes"] = sensor_frame_size();
}

template <class Done>
bool wait_for(bridge::Transport& transport, Done done) {
  const auto deadline = Clock::now() + std::chrono::seconds(2);
  while (!done()) {
    if (Clock::now() > deadline) return false;
    transport.handle(100);
  }
  return true;
}

void BM_RawLcmPingPong(benchmark::State& state) {
  Process echo({own_directory() + "/bench_bridge_roundtrip", "--echo", kRawUrl});
  bridge::LcmTransport transport(kRawUrl);
  std::vector<std::uint8_t> payload(static_cast<std::size_t>(sensor_frame_size()), 0x42);
  std::uint32_t sent = 0, received = 0;
  lcm_subscribe(
      transport.lcm(), "PONG",
      [](const lcm_recv_buf_t* buffer, const char*, void* into) {
        std::memcpy(into, buffer->data, sizeof(std::uint32_t));
      },
      &received);
  const auto ping = [&] {
    ++sent;
    std::memcpy(payload.data(), &sent, sizeof sent);
    lcm_publish(transport.lcm(), "PING", payload.data(), static_cast<unsigned>(payload.size()));
    return wait_for(transport, [&] { return received == sent; });
  };
  for (int i = 0; i < 50 && !ping(); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));  // echo up
  std::vector<double> round_trips_us;
  for (auto _ : state) {
    const auto start = Clock::now();
    if (!ping()) {
      state.SkipWithError("the echo process stopped answering");
      break;
    }
    const std::chrono::duration<double, std::micro> took = Clock::now() - start;
    round_trips_us.push_back(took.count());
    state.SetIterationTime(took.count() / 1e6);
  }
  report(state, round_trips_us);
}

long peak_rss_kb(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("VmHWM:", 0) == 0) return std::stol(line.substr(6));
  }
  return -1;
}

void BM_BrainRoundTrip(benchmark::State& state) {
  Process brain({own_directory() + "/klopfdog-brain", "--config",
                 std::string(KLOPFDOG_CONFIG_DIR) + "/natural-training.yaml", "--lcm-url", kBrainUrl});
  bridge::LcmTransport transport(kBrainUrl);
  bridge::Publisher publisher(transport);
  const bridge::Channels channels;
  std::int64_t answered = -1;
  bridge::Inbox<lcmt_action_command> commands(
      &transport, channels.action_command, [&](const lcmt_action_command& m) { answered = m.frame_number; });
  bool brain_up = false;
  bridge::Inbox<lcmt_heartbeat> heartbeats(&transport, channels.brain_heartbeat,
                                           [&](const lcmt_heartbeat&) { brain_up = true; });
  if (!wait_for(transport, [&] { return brain_up; })) {
    state.SkipWithError("klopfdog brain did not start");
    return;
  }
  std::int64_t n = 0;
  const auto round_trip = [&] {
    const auto frame = frame_at(n++);
    publisher.publish(channels.sensor_frame, frame);
    return wait_for(transport, [&] { return answered == frame.frame_number; });
  };
  for (int i = 0; i < 100; ++i) round_trip();  // warm up
  std::vector<double> round_trips_us;
  for (auto _ : state) {
    const auto start = Clock::now();
    if (!round_trip()) {
      state.SkipWithError("the brain stopped answering");
      break;
    }
    const std::chrono::duration<double, std::micro> took = Clock::now() - start;
    round_trips_us.push_back(took.count());
    state.SetIterationTime(took.count() / 1e6);
  }
  report(state, round_trips_us);
  state.counters["brain_peak_rss_MB"] = static_cast<double>(peak_rss_kb(brain.pid())) / 1024.0;
}

BENCHMARK(BM_RawLcmPingPong)->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BrainRoundTrip)->UseManualTime()->Unit(benchmark::kMicrosecond);

}  // namespace

// Anonymous resident memory (heap, stacks): what a leak grows. Total RSS also counts
// library code paged in the first time a rare path runs.
long resident_kb(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("RssAnon:", 0) == 0) return std::stol(line.substr(8));
  }
  return -1;
}

int soak(double seconds) {
  const std::string url = "udpm://239.255.76.67:7793?ttl=0";
  Process brain({own_directory() + "/klopfdog-brain", "--config",
                 std::string(KLOPFDOG_CONFIG_DIR) + "/natural-training.yaml", "--lcm-url", url});
  bridge::LcmTransport transport(url);
  bridge::Publisher publisher(transport);
  const bridge::Channels channels;
  std::int64_t answered = -1;
  long long late = 0;
  bridge::Inbox<lcmt_heartbeat> acks(&transport, channels.brain_heartbeat,
                                     [&](const lcmt_heartbeat& h) { answered = h.last_frame_number; });
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const auto start = Clock::now();
  auto next = start;
  std::vector<long> brain_kb, body_kb;  // one sample a minute
  std::printf("minute  brain_anon_kB  body_anon_kB  late_acks\n");
  for (std::int64_t n = 0; Clock::now() - start < std::chrono::duration<double>(seconds); ++n) {
    auto frame = frame_at(n);
    frame.utime = n * 32000;
    frame.frame_number = n * 4;
    publisher.publish(channels.sensor_frame, frame);
    next += std::chrono::milliseconds(32);
    while (Clock::now() < next) transport.handle(1);
    if (answered != frame.frame_number) ++late;
    if (n % (60000 / 32) == 60000 / 32 - 1) {
      brain_kb.push_back(resident_kb(brain.pid()));
      body_kb.push_back(resident_kb(::getpid()));
      std::printf("%6zu  %13ld  %12ld  %9lld\n", brain_kb.size(), brain_kb.back(), body_kb.back(), late);
      std::fflush(stdout);
    }
  }
  // Start-up settles within the first minutes (pages touched once); growth over the
  // second half of the run is what a leak looks like.
  const std::size_t half = brain_kb.size() / 2;
  const bool grew =
      brain_kb.size() >= 2 && (brain_kb.back() > brain_kb[half] || body_kb.back() > body_kb[half]);
  std::printf("brain peak %.1f MB; %s\n", static_cast<double>(peak_rss_kb(brain.pid())) / 1024.0,
              brain_kb.size() < 2 ? "too short to judge growth (run at least 2 minutes)"
              : grew              ? "anonymous resident memory GREW over the second half"
                                  : "no growth over the second half");
  return grew ? 1 : 0;
}

int main(int argc, char** argv) {
  if (argc == 3 && std::strcmp(argv[1], "--echo") == 0) return run_echo(argv[2]);
  if (argc == 3 && std::strcmp(argv[1], "--soak") == 0) return soak(std::stod(argv[2]));
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
