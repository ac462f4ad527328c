// Virtual subjects per hour on this machine, and where a subject's time goes.
//
//   bench_study_throughput [--subjects N] [--jobs J] [--seed S] [--split-subjects M]
//
// Runs N subjects of the default study (both phases, both sets) in J worker processes,
// as `klopfdog experiment` does, and prints subjects per hour of wall time. Then runs M
// subjects in this process, one arena at a time, and prints the share of their time in
// physics, rendering, detection, the brain and the rest (the subject, the judge, the
// HAL's stimuli). A walking dog's physics, timed alone, gives the machine's speed, so
// runs on different days can be compared (docs/study.md#throughput).
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#include "klopfdog/robot/motion.hpp"
#include "klopfdog/sim/dog_world.hpp"
#include "klopfdog/study/bridge_arena.hpp"
#include "klopfdog/study/sim_arena.hpp"
#include "klopfdog/study/study.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using klopfdog::study::Arena;
using klopfdog::study::ArenaWrapper;
using klopfdog::study::SimArena;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

struct Options {
  int subjects = 8;
  int jobs = 2;
  int split_subjects = 1;
  std::uint64_t seed = 2004;
};

Options parse(int argc, char** argv) {
  Options options;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string name = argv[i];
    const long value = std::strtol(argv[i + 1], nullptr, 10);
    if (name == "--subjects")
      options.subjects = static_cast<int>(value);
    else if (name == "--jobs")
      options.jobs = static_cast<int>(value);
    else if (name == "--split-subjects")
      options.split_subjects = static_cast<int>(value);
    else if (name == "--seed")
      options.seed = static_cast<std::uint64_t>(value);
    else
      throw std::invalid_argument("unknown option " + name);
  }
  if ((argc - 1) % 2 != 0 || options.subjects < 1 || options.jobs < 1 || options.split_subjects < 0)
    throw std::invalid_argument(
        "usage: bench_study_throughput [--subjects N>=1] [--jobs J>=1] [--seed S] [--split-subjects M>=0]");
  return options;
}

klopfdog::study::StudyConfig study_config(const Options& options, int subjects) {
  klopfdog::study::StudyConfig config;
  config.seed = options.seed;
  config.subjects = subjects;
  config.config_dir = KLOPFDOG_CONFIG_DIR;
  config.version = KLOPFDOG_VERSION;
  config.arena = klopfdog::study::simulated_dog();
  return config;
}

// The split, summed over every arena the subjects ran on.
struct Split {
  std::int64_t physics_ns = 0, render_ns = 0, detect_ns = 0, brain_ns = 0, frames = 0, resting_frames = 0;
};

// A SimArena that adds its costs to a Split when its trial is over.
struct OwnedArena {
  std::unique_ptr<SimArena> arena;
};
class CostedArena final : private OwnedArena, public ArenaWrapper {
 public:
  CostedArena(std::unique_ptr<SimArena> arena, Split& split)
      : OwnedArena{std::move(arena)}, ArenaWrapper(*OwnedArena::arena), split_(split) {}
  ~CostedArena() override {
    const klopfdog::sim::CostSplit costs = OwnedArena::arena->body().costs();
    split_.physics_ns += costs.physics_ns;
    split_.render_ns += costs.render_ns;
    split_.detect_ns += costs.detect_ns;
    split_.frames += costs.frames;
    split_.resting_frames += costs.resting_frames;
    split_.brain_ns += OwnedArena::arena->brain_ns();
  }

 private:
  Split& split_;
};

int run_rate(const Options& options) {
  const klopfdog::study::StudyConfig config = study_config(options, options.subjects);
  std::vector<int> subjects(static_cast<std::size_t>(options.subjects));
  std::iota(subjects.begin(), subjects.end(), 0);
  const Clock::time_point start = Clock::now();
  const auto rows = klopfdog::study::run_subjects(config, subjects, options.jobs, [](int, int) {});
  const double wall = seconds_since(start);
  rusage children{};
  ::getrusage(RUSAGE_CHILDREN, &children);
  const double cpu = static_cast<double>(children.ru_utime.tv_sec + children.ru_stime.tv_sec) +
                     static_cast<double>(children.ru_utime.tv_usec + children.ru_stime.tv_usec) / 1e6;
  std::printf(
      "%d subjects (%zu trials) in %d workers: %.1f s wall, %.1f s of worker CPU (%.2f s a subject), "
      "%.0f subjects an hour; peak worker memory %.1f MiB\n",
      options.subjects, rows.size(), options.jobs, wall, cpu, cpu / options.subjects,
      3600.0 * options.subjects / wall, static_cast<double>(children.ru_maxrss) / 1024.0);
  return rows.empty() ? 1 : 0;
}

double share(std::int64_t part, double total_s) { return 100.0 * static_cast<double>(part) / 1e9 / total_s; }

int run_split(const Options& options) {
  if (options.split_subjects == 0) return 0;
  Split split;
  klopfdog::study::StudyConfig config = study_config(options, options.split_subjects);
  config.arena = [&split](const klopfdog::core::BrainConfig& brain, std::uint64_t seed,
                          const std::string&) -> std::unique_ptr<Arena> {
    return std::make_unique<CostedArena>(
        std::make_unique<SimArena>(klopfdog::study::SimArenaConfig{brain, seed, true}), split);
  };
  const Clock::time_point start = Clock::now();
  std::size_t trials = 0;
  for (int i = 0; i < options.split_subjects; ++i) trials += klopfdog::study::run_subject(config, i).size();
  const double total = seconds_since(start);
  const std::int64_t measured = split.physics_ns + split.render_ns + split.detect_ns + split.brain_ns;
  std::printf(
      "split over %d subject(s), %zu trials, %.1f s in this process, %.0f s simulated, %.0f%% of frames at "
      "rest: physics %.1f%%, rendering %.1f%%, detection %.1f%%, brain %.1f%%, subject and the rest %.1f%%\n",
      options.split_subjects, trials, total, static_cast<double>(split.frames) * 0.008,
      100.0 * static_cast<double>(split.resting_frames) / static_cast<double>(split.frames),
      share(split.physics_ns, total), share(split.render_ns, total), share(split.detect_ns, total),
      share(split.brain_ns, total), 100.0 - share(measured, total));
  return split.frames > 0 ? 0 : 1;
}

// The machine's speed: 10 s of a walking dog's physics alone, in real-time factors.
void print_machine_speed() {
  klopfdog::sim::DogWorldConfig config;
  klopfdog::motion::MotionGenerator generator(klopfdog::motion::kStand);
  generator.next_frame(config.initial_joints.data());
  klopfdog::sim::DogWorld world(config);
  generator.request(klopfdog::motion::kWalkForward);
  klopfdog::sim::JointAngles targets{};
  const Clock::time_point start = Clock::now();
  for (int frame = 0; frame < 1250; ++frame) {
    generator.next_frame(targets.data());
    world.set_joint_targets(targets);
    world.step_frame();
  }
  std::printf("machine: a walking dog's physics alone runs %.1fx real time\n", 10.0 / seconds_since(start));
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Options options = parse(argc, argv);
    print_machine_speed();
    const int rate = run_rate(options);
    const int split = run_split(options);
    return rate != 0 || split != 0 ? 1 : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_study_throughput: %s\n", e.what());
    return 2;
  }
}
