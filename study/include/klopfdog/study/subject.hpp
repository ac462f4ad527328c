// A model of a human subject in the paper's experiments (section 6): how long
// they think, how fast they react, how they search for a US (a like-dog prior
// against none), how their timing jitters when pairing a button with a US, and
// when they decide a button "works". Seeded: the same seed, the same person.
// docs/study.md explains every parameter and how the defaults were calibrated.
#pragma once

#include <array>
#include <cstdint>
#include <random>
#include <string>

#include "klopfdog/robot/actions.hpp"

namespace klopfdog::study {

// What a person can do to the dog. The last four are things people do to dogs that
// the ERS-7's brain does not sense here (its paws, tail, voice and the nose IR are
// not inputs): they cost time and never work.
enum class Gesture {
  kShowBall = 0,
  kPatHead,
  kPressBack,
  kHandAtChest,
  kPressChin,
  kTouchPaw,
  kStrokeTail,
  kCallName,
  kWaveHand,
  kCount
};
inline constexpr int kGestureCount = static_cast<int>(Gesture::kCount);
const char* gesture_name(Gesture gesture);
// The gesture that gives a stimulus (ball, head, back, chest, chin); throws for others.
Gesture gesture_for_stimulus(const std::string& stimulus);

// The actions a subject is asked for are the brain's, actions::kBrainActions.
int task_action_index(actions::Action action);  // 0..2, -1 for others

struct SubjectParameters {
  // Timing of a person.
  double reaction_s = 0.45;    // from the dog's response to the person noticing it
  double think_mean_s = 10.5;  // deliberation before each attempt, pairing or probe (lognormal mean)
  double think_sd_s = 5.0;     //   and its standard deviation
  double person_sd = 0.15;     // between-person spread: log-sd of a per-subject factor on think time
  // Finding the US.
  double prior_strength = 0.85;  // 0: no prior, every gesture alike; 1: only the like-dog prior
  double retry_factor = 0.35;    // a gesture that failed is this much less likely to be tried again
  double watch_s = 1.5;          // how long the person watches for a response after a gesture
  double give_up_s = 600.0;      // a search that takes longer is recorded as not found
  // Pairing a button (CS) with a US.
  double lead_mean_s = 0.20;      // the button goes down this long before the US
  double lead_sd_s = 0.08;        // timing jitter of that lead (normal, cut at 0)
  double us_hold_s = 1.0;         // how long the US (and the button) are held
  int pairings_per_probe = 2;     // pairings between two tries of the button alone
  int probes_to_trust = 1;        // consecutive successful tries before the button "works"
  int max_pairings = 16;          // per button, before giving up on it
  double slip_rate = 0.03;        // chance per pairing of giving the other set's US, before the prior's pull
  double practice_factor = 0.85;  // think time in the second training, relative to the first
  // Doing the task.
  double forward_release_m = 0.30;  // lets go of the forward button at this progress (the bout carries on)
  double back_release_m = 0.14;     // lets go of the backward button this near the start
  double estimate_sd_m = 0.03;      // error of the person's judgement of distance
  double sit_wait_s = 2.8;          // how long the person lets the dog sit
  int max_task_attempts = 3;

  std::string describe() const;  // key=value;... for rows and reports
};

// Sets one parameter by its name in describe(); false for an unknown name or a bad value.
bool set_parameter(SubjectParameters& parameters, const std::string& name, const std::string& value);

// The like-dog prior: how strongly a person who treats the robot as a dog would try
// each gesture to get each action (docs/study.md: where the numbers come from).
// Rows follow actions::kBrainActions.
using GesturePrior = std::array<std::array<double, kGestureCount>, 3>;
const GesturePrior& like_dog_prior();

class Subject {
 public:
  Subject(const SubjectParameters& parameters, std::uint64_t seed);
  const SubjectParameters& parameters() const { return parameters_; }
  std::mt19937_64& random() { return random_; }
  double think_s();             // one deliberation
  double lead_s();              // one button-to-US lead
  double noisy(double metres);  // a distance as the person judges it
  void set_practice(bool second_training) { practice_ = second_training ? parameters_.practice_factor : 1.0; }
  // The search weights for the wanted action: (1 - s) uniform + s * like-dog prior.
  std::array<double, kGestureCount> search_weights(actions::Action wanted) const;
  double person_factor() const { return person_factor_; }

 private:
  SubjectParameters parameters_;
  std::mt19937_64 random_;
  double person_factor_ = 1.0;
  double practice_ = 1.0;
};

// Seeds derived from a study seed: a subject's from its index, a trial's from the
// subject's and the trial's number. splitmix64, so neighbouring indices differ widely.
std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t index);

}  // namespace klopfdog::study
