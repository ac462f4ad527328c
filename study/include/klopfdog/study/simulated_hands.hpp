// What the two arenas of the simulated dog (SimArena in process, BridgeArena over LCM)
// do alike: the trainer's acts carried out on the simulated world, the ball held in
// front of a dog that walks after it, and the ground truth the study observes.
#pragma once

#include "klopfdog/sim/sim_body.hpp"
#include "klopfdog/study/arena.hpp"

namespace klopfdog::study {

class SimulatedHands {
 public:
  // Carries `act` out with the dog's trainer; true when it showed or hid the ball.
  bool act(sim::Trainer& trainer, const TrainerAct& act);
  // Before each update: a ball that follows the dog is put back where it was held,
  // relative to the dog (a person luring it).
  void hold_ball_in_front(sim::Trainer& trainer) const;

 private:
  BallPlacement ball_;
  bool follows_ = false;
};

// The ground truth of `body`, its time counted from `start_time_s`, into `o`.
void observe_truth(const sim::SimBody& body, double start_time_s, Observation& o);
// Where the ball is now (after the trainer's hand moved it), into `o`.
void observe_ball(const sim::SimBody& body, Observation& o);

}  // namespace klopfdog::study
