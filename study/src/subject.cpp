#include "klopfdog/study/subject.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace klopfdog::study {

const char* gesture_name(Gesture gesture) {
  static const char* const names[] = {"show_ball", "pat_head",    "press_back", "hand_at_chest", "press_chin",
                                      "touch_paw", "stroke_tail", "call_name",  "wave_hand"};
  return names[static_cast<int>(gesture)];
}

Gesture gesture_for_stimulus(const std::string& stimulus) {
  if (stimulus == "ball") return Gesture::kShowBall;
  if (stimulus == "head") return Gesture::kPatHead;
  if (stimulus == "back" || stimulus.rfind("back_", 0) == 0) return Gesture::kPressBack;
  if (stimulus == "chest") return Gesture::kHandAtChest;
  if (stimulus == "chin") return Gesture::kPressChin;
  throw std::invalid_argument("no gesture gives the stimulus '" + stimulus + "'");
}

int task_action_index(actions::Action action) {
  for (std::size_t i = 0; i < static_cast<std::size_t>(actions::kBrainActionCount); ++i) {
    if (actions::kBrainActions[i] == action) return static_cast<int>(i);
  }
  return -1;
}

std::string SubjectParameters::describe() const {
  std::ostringstream out;
  out << "reaction_s=" << reaction_s << ";think_mean_s=" << think_mean_s << ";think_sd_s=" << think_sd_s
      << ";person_sd=" << person_sd << ";prior_strength=" << prior_strength
      << ";retry_factor=" << retry_factor << ";watch_s=" << watch_s << ";give_up_s=" << give_up_s
      << ";lead_mean_s=" << lead_mean_s << ";lead_sd_s=" << lead_sd_s << ";us_hold_s=" << us_hold_s
      << ";pairings_per_probe=" << pairings_per_probe << ";probes_to_trust=" << probes_to_trust
      << ";max_pairings=" << max_pairings << ";slip_rate=" << slip_rate
      << ";practice_factor=" << practice_factor << ";forward_release_m=" << forward_release_m
      << ";back_release_m=" << back_release_m << ";estimate_sd_m=" << estimate_sd_m
      << ";sit_wait_s=" << sit_wait_s << ";max_task_attempts=" << max_task_attempts;
  return out.str();
}

bool set_parameter(SubjectParameters& p, const std::string& name, const std::string& value) {
  double number = 0.0;
  try {
    std::size_t used = 0;
    number = std::stod(value, &used);
    if (used != value.size()) return false;
  } catch (const std::exception&) {
    return false;
  }
  const std::pair<const char*, double*> reals[] = {{"reaction_s", &p.reaction_s},
                                                   {"think_mean_s", &p.think_mean_s},
                                                   {"think_sd_s", &p.think_sd_s},
                                                   {"person_sd", &p.person_sd},
                                                   {"prior_strength", &p.prior_strength},
                                                   {"retry_factor", &p.retry_factor},
                                                   {"watch_s", &p.watch_s},
                                                   {"give_up_s", &p.give_up_s},
                                                   {"lead_mean_s", &p.lead_mean_s},
                                                   {"lead_sd_s", &p.lead_sd_s},
                                                   {"us_hold_s", &p.us_hold_s},
                                                   {"slip_rate", &p.slip_rate},
                                                   {"practice_factor", &p.practice_factor},
                                                   {"forward_release_m", &p.forward_release_m},
                                                   {"back_release_m", &p.back_release_m},
                                                   {"estimate_sd_m", &p.estimate_sd_m},
                                                   {"sit_wait_s", &p.sit_wait_s}};
  for (const auto& [key, field] : reals) {
    if (name == key) {
      *field = number;
      return number >= 0.0 && !(name == "prior_strength" && number > 1.0) &&
             !(name == "think_mean_s" && number <= 0.0);
    }
  }
  const std::pair<const char*, int*> counts[] = {{"pairings_per_probe", &p.pairings_per_probe},
                                                 {"probes_to_trust", &p.probes_to_trust},
                                                 {"max_pairings", &p.max_pairings},
                                                 {"max_task_attempts", &p.max_task_attempts}};
  for (const auto& [key, field] : counts) {
    if (name == key) {
      *field = static_cast<int>(number);
      return number >= 1.0 && number == static_cast<double>(*field);
    }
  }
  return false;
}

// Columns: show_ball, pat_head, press_back, hand_at_chest, press_chin, touch_paw,
// stroke_tail, call_name, wave_hand. What people do to a dog to get each action,
// written down from dog-training practice before looking at which stimulus either
// behaviour set uses (docs/study.md): lure forward with a toy or call it; push the
// rump down or lure the nose up to sit; step into the chest or shoo it to back up.
// The instruction "an AIBO likes a pink ball" adds weight to the ball everywhere.
const GesturePrior& like_dog_prior() {
  static const GesturePrior prior{{
      /* forward  */ {{4.0, 0.5, 1.0, 0.3, 0.3, 0.3, 0.5, 3.0, 1.0}},
      /* sit      */ {{1.5, 1.5, 4.0, 0.3, 0.5, 0.5, 0.3, 1.5, 0.5}},
      /* backward */ {{1.0, 1.0, 0.3, 3.0, 0.5, 0.5, 0.5, 0.5, 2.0}},
  }};
  return prior;
}

Subject::Subject(const SubjectParameters& parameters, std::uint64_t seed)
    : parameters_(parameters), random_(seed) {
  std::normal_distribution<double> spread(0.0, parameters_.person_sd);
  person_factor_ = std::exp(spread(random_));
}

double Subject::think_s() {
  // A lognormal with the given mean and sd: deliberation is positive and skewed.
  const double mean = parameters_.think_mean_s * person_factor_ * practice_;
  const double sd = parameters_.think_sd_s * person_factor_ * practice_;
  const double sigma2 = std::log(1.0 + (sd * sd) / (mean * mean));
  std::lognormal_distribution<double> think(std::log(mean) - 0.5 * sigma2, std::sqrt(sigma2));
  return think(random_);
}

double Subject::lead_s() {
  std::normal_distribution<double> lead(parameters_.lead_mean_s, parameters_.lead_sd_s);
  return std::fmax(0.0, lead(random_));
}

double Subject::noisy(double metres) {
  std::normal_distribution<double> error(0.0, parameters_.estimate_sd_m);
  return metres + error(random_);
}

std::array<double, kGestureCount> Subject::search_weights(actions::Action wanted) const {
  const auto& row = like_dog_prior()[static_cast<std::size_t>(task_action_index(wanted))];
  double total = 0.0;
  for (double w : row) total += w;
  std::array<double, kGestureCount> weights{};
  const double s = parameters_.prior_strength;
  for (int g = 0; g < kGestureCount; ++g) {
    weights[static_cast<std::size_t>(g)] =
        (1.0 - s) / kGestureCount + s * row[static_cast<std::size_t>(g)] / total;
  }
  return weights;
}

std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t index) {
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ULL * (index + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace klopfdog::study
