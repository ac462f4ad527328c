// The paper's two phases (section 6.1) as a virtual subject carries them out on
// an arena: finding the US of one installed behaviour, and training the three
// back buttons by classical conditioning, then doing the task with them.
#pragma once

#include <array>
#include <string>

#include "klopfdog/study/arena.hpp"
#include "klopfdog/study/judge.hpp"
#include "klopfdog/study/subject.hpp"

namespace klopfdog::study {

struct FindingResult {
  bool found = false;
  double time_s = 0.0;  // from the start of the search to the person noticing the response
  int attempts = 0;     // gestures tried
  std::string tried;    // the gestures, in order, separated by '+'
};

// The subject looks for the stimulus that makes the dog do `wanted`; the arena's
// brain has only that one behaviour installed.
FindingResult find_us(Subject& subject, Arena& arena, actions::Action wanted);

// How a subject means to train the dog: which button gets which action, and
// which US they give for it (rows follow actions::kBrainActions).
struct TrainingPlan {
  std::array<hal::TouchSensor, 3> button{hal::TouchSensor::kBackFront, hal::TouchSensor::kBackMiddle,
                                         hal::TouchSensor::kBackRear};
  std::array<Gesture, 3> us{};          // the US they give while pairing
  std::array<Gesture, 3> confusable{};  // the other set's US, which a slip gives instead
  bool trust_any_response = false;      // a careless trainer: any response counts as "works"
};

// The plan of a subject who learned the set's US in the first phase: the US of
// each action comes from the brain's neurons.
TrainingPlan plan_for(const std::array<std::string, 3>& us_of_action,
                      const std::array<std::string, 3>& other_us);

struct TrainingResult {
  bool success = false;
  double time_s = 0.0;            // from the start of training to the task's end (or giving up)
  std::array<int, 3> pairings{};  // per button, all attempts together
  int probes = 0;
  int slips = 0;  // pairings given the other set's US
  int task_attempts = 0;
  Verdict verdict;  // of the last task attempt
};

TrainingResult train_and_perform(Subject& subject, Arena& arena, const TrainingPlan& plan,
                                 const TaskThresholds& thresholds = {});

}  // namespace klopfdog::study
