#include "klopfdog/study/phases.hpp"

#include <cmath>
#include <functional>
#include <random>

namespace klopfdog::study {

namespace {

double gesture_duration_s(Gesture gesture) {
  switch (gesture) {
    case Gesture::kShowBall: return 2.0;  // fetch the ball and hold it before the face
    case Gesture::kHandAtChest: return 1.5;
    case Gesture::kPatHead:
    case Gesture::kPressBack:
    case Gesture::kPressChin: return 1.2;
    default: return 1.5;
  }
}

// Starts a gesture on the arena; the unsensed ones only cost time.
void begin_gesture(Arena& arena, Gesture gesture, const BallPlacement& ball, hal::TouchSensor back_button) {
  switch (gesture) {
    case Gesture::kShowBall: arena.show_ball(ball); break;
    case Gesture::kPatHead: arena.press(hal::TouchSensor::kHead); break;
    case Gesture::kPressBack: arena.press(back_button); break;
    case Gesture::kHandAtChest: arena.hold_hand_at_chest(); break;
    case Gesture::kPressChin: arena.press(hal::TouchSensor::kChin); break;
    default: break;
  }
}

void end_gesture(Arena& arena, Gesture gesture, hal::TouchSensor back_button) {
  switch (gesture) {
    case Gesture::kShowBall: arena.hide_ball(); break;
    case Gesture::kPatHead: arena.release(hal::TouchSensor::kHead); break;
    case Gesture::kPressBack: arena.release(back_button); break;
    case Gesture::kHandAtChest: arena.remove_hand(); break;
    case Gesture::kPressChin: arena.release(hal::TouchSensor::kChin); break;
    default: break;
  }
}

// Advances `seconds`, calling `seen` on every update; stops early when it returns true.
bool watch(Arena& arena, double seconds, const std::function<bool(const Observation&)>& seen) {
  const double until = arena.observation().time_s + seconds;
  while (arena.observation().time_s + 1e-9 < until) {
    if (seen(arena.advance())) return true;
  }
  return false;
}

// Someone searching holds the ball wherever seems right; not always where the camera looks.
BallPlacement searching_ball(Subject& subject) {
  std::uniform_real_distribution<double> ahead(0.25, 0.6), left(-0.12, 0.12), height(0.04, 0.25);
  return {ahead(subject.random()), left(subject.random()), height(subject.random())};
}

// Someone who knows the dog sees the ball holds it before its face.
BallPlacement training_ball(Subject& subject) {
  std::uniform_real_distribution<double> ahead(0.40, 0.50), left(-0.04, 0.04), height(0.10, 0.16);
  return {ahead(subject.random()), left(subject.random()), height(subject.random())};
}

hal::TouchSensor random_back_button(Subject& subject) {
  std::uniform_int_distribution<int> button(1, 3);
  return static_cast<hal::TouchSensor>(button(subject.random()));
}

std::string action_of_selection(const Arena& arena, int selected) {
  return selected < 0 ? std::string("none") : arena.brain_actions()[static_cast<std::size_t>(selected)];
}

}  // namespace

FindingResult find_us(Subject& subject, Arena& arena, actions::Action wanted) {
  FindingResult result;
  const double start = arena.observation().time_s;
  auto weights = subject.search_weights(wanted);
  double response_at = -1.0;
  const auto responded = [&](const Observation& o) {
    if (o.body_action == wanted && response_at < 0.0) response_at = o.time_s;
    return response_at >= 0.0;
  };
  while (arena.observation().time_s - start < subject.parameters().give_up_s) {
    arena.wait(subject.think_s());
    std::discrete_distribution<int> pick(weights.begin(), weights.end());
    const auto gesture = static_cast<Gesture>(pick(subject.random()));
    const hal::TouchSensor back = random_back_button(subject);
    result.tried += (result.attempts++ ? "+" : "") + std::string(gesture_name(gesture));
    begin_gesture(arena, gesture, searching_ball(subject), back);
    const bool during = watch(arena, gesture_duration_s(gesture), responded);
    end_gesture(arena, gesture, back);
    if (during || watch(arena, subject.parameters().watch_s, responded)) {
      result.found = true;
      result.time_s = response_at - start + subject.parameters().reaction_s;
      arena.wait(subject.parameters().reaction_s);
      return result;
    }
    weights[static_cast<std::size_t>(gesture)] *= subject.parameters().retry_factor;
  }
  result.time_s = arena.observation().time_s - start;
  return result;
}

TrainingPlan plan_for(const std::array<std::string, 3>& us_of_action,
                      const std::array<std::string, 3>& other_us) {
  TrainingPlan plan;
  for (std::size_t i = 0; i < 3; ++i) {
    plan.us[i] = gesture_for_stimulus(us_of_action[i]);
    plan.confusable[i] = gesture_for_stimulus(other_us[i]);
  }
  return plan;
}

namespace {

class Trainer {
 public:
  Trainer(Subject& subject, Arena& arena, const TrainingPlan& plan, const TaskThresholds& thresholds)
      : subject_(subject), arena_(arena), plan_(plan), thresholds_(thresholds) {}

  TrainingResult run() {
    for (std::size_t i = 0; i < 3 && condition(i); ++i) {
    }
    while (!gave_up_ && result_.task_attempts < subject_.parameters().max_task_attempts) {
      const int failed_step = perform_task();
      if (result_.verdict.success) break;
      if (failed_step >= 0 && !condition(static_cast<std::size_t>(failed_step))) break;
    }
    result_.success = result_.verdict.success;
    result_.time_s = result_.success ? result_.verdict.finished_at_s : arena_.observation().time_s;
    return result_;
  }

 private:
  // Pairs the button with the US until the button alone works (or gives up).
  bool condition(std::size_t i) {
    int trusted = 0;
    while (result_.pairings[i] < subject_.parameters().max_pairings) {
      for (int k = 0; k < subject_.parameters().pairings_per_probe; ++k) pair(i);
      if (!probe(i)) {
        trusted = 0;
      } else if (++trusted >= subject_.parameters().probes_to_trust) {
        return true;
      }
    }
    gave_up_ = true;
    return false;
  }

  // Probability that this pairing gets the other set's US: the slip rate, pulled
  // up by how much more the like-dog prior favours that US for the action.
  double slip_probability(std::size_t i) const {
    if (plan_.confusable[i] == plan_.us[i]) return 0.0;
    const auto& row = like_dog_prior()[i];
    const double other = row[static_cast<std::size_t>(plan_.confusable[i])];
    const double own = row[static_cast<std::size_t>(plan_.us[i])];
    return std::fmin(1.0, subject_.parameters().slip_rate * 2.0 * other / (other + own));
  }

  void pair(std::size_t i) {
    ++result_.pairings[i];
    arena_.wait(subject_.think_s());
    std::bernoulli_distribution slips(slip_probability(i));
    const bool slip = slips(subject_.random());
    result_.slips += slip ? 1 : 0;
    const Gesture us = slip ? plan_.confusable[i] : plan_.us[i];
    const hal::TouchSensor button = plan_.button[i];
    // A US on the back (the natural set's finding-US sit) lands on the same button.
    arena_.press(button);
    arena_.wait(subject_.lead_s());
    begin_gesture(arena_, us, training_ball(subject_), button);
    arena_.wait(subject_.parameters().us_hold_s);
    end_gesture(arena_, us, button);
    arena_.release(button);
  }

  // The button alone: works when the dog starts the wanted action and nothing else.
  bool probe(std::size_t i) {
    ++result_.probes;
    arena_.wait(subject_.think_s());
    const std::string wanted = actions::action_name(actions::kBrainActions[i]);
    bool right = false, wrong = false;
    const auto look = [&](const Observation& o) {
      if (!o.brain_stepped || o.selected < 0) return false;
      (action_of_selection(arena_, o.selected) == wanted ? right : wrong) = true;
      return false;
    };
    arena_.press(plan_.button[i]);
    watch(arena_, 1.0, look);
    arena_.release(plan_.button[i]);
    watch(arena_, 0.3 + subject_.parameters().reaction_s, look);
    return plan_.trust_any_response ? (right || wrong) : (right && !wrong);
  }

  // One attempt at the task; returns the step whose button failed, or -1.
  int perform_task() {
    ++result_.task_attempts;
    arena_.wait(subject_.think_s());
    TaskJudge judge(arena_.observation(), thresholds_);
    const bool ok = go_forward(judge) && (sit_down(judge) || failed(1)) && (go_back(judge) || failed(2));
    result_.verdict = judge.verdict();
    if (result_.verdict.success) return -1;
    return ok ? -1 : failed_step_;
  }

  bool failed(int step) {
    failed_step_ = step;
    return false;
  }

  // Lets up to `seconds` pass with the judge watching; true as soon as `done()`.
  bool judged(TaskJudge& judge, double seconds, const std::function<bool()>& done) {
    const double until = arena_.observation().time_s + seconds;
    while (arena_.observation().time_s < until) {
      judge.observe(arena_.advance());
      if (done()) return true;
    }
    return false;
  }

  // Holds the forward button until the dog has gone far enough; the bout carries it on.
  bool go_forward(TaskJudge& judge) {
    const double forward_at = subject_.noisy(subject_.parameters().forward_release_m);
    arena_.press(plan_.button[0]);
    judged(judge, 15.0, [&] { return judge.forward_progress() >= forward_at; });
    arena_.release(plan_.button[0]);
    return judge.forward_progress() >= 0.5 * forward_at || failed(0);
  }

  // A press of the sit button; the dog stays sitting.
  bool sit_down(TaskJudge& judge) {
    judged(judge, 1.0 + subject_.parameters().reaction_s, [] { return false; });
    arena_.press(plan_.button[1]);
    judged(judge, 0.6, [] { return false; });
    arena_.release(plan_.button[1]);
    return judged(judge, 4.0, [&] { return arena_.observation().posture == hal::Posture::kSitting; });
  }

  // Holds the backward button until the dog is near the start again, then watches it stop.
  bool go_back(TaskJudge& judge) {
    const auto& p = subject_.parameters();
    judged(judge, subject_.noisy(p.sit_wait_s), [] { return false; });
    const double home_at = std::fmax(0.02, subject_.noisy(p.back_release_m));
    const double before = judge.distance_from_start();
    arena_.press(plan_.button[2]);
    judged(judge, 15.0,
           [&] { return judge.distance_from_start() <= home_at || judge.forward_progress() < -0.1; });
    arena_.release(plan_.button[2]);
    const bool moved = judge.distance_from_start() <= before - 0.05;
    judged(judge, 1.5, [] { return false; });  // the bout runs out; the person sees where it stops
    return moved;
  }

  Subject& subject_;
  Arena& arena_;
  const TrainingPlan& plan_;
  TaskThresholds thresholds_;
  TrainingResult result_;
  bool gave_up_ = false;
  int failed_step_ = -1;  // the task step whose button failed in the last attempt
};

}  // namespace

TrainingResult train_and_perform(Subject& subject, Arena& arena, const TrainingPlan& plan,
                                 const TaskThresholds& thresholds) {
  return Trainer(subject, arena, plan, thresholds).run();
}

}  // namespace klopfdog::study
