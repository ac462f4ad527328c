#include "klopfdog/study/simulated_hands.hpp"

#include <cmath>

namespace klopfdog::study {

bool SimulatedHands::act(sim::Trainer& trainer, const TrainerAct& act) {
  switch (act.kind) {
    case TrainerAct::Kind::kPress: trainer.press(act.touch); return false;
    case TrainerAct::Kind::kRelease: trainer.release(act.touch); return false;
    case TrainerAct::Kind::kHandAtChest: trainer.hold_hand_at_chest(); return false;
    case TrainerAct::Kind::kHandAway: trainer.remove_hand(); return false;
    case TrainerAct::Kind::kShowBall:
      ball_ = act.ball;
      follows_ = act.ball.follow;
      trainer.show_ball_in_front(ball_.ahead_m, ball_.left_m, ball_.height_m);
      return true;
    case TrainerAct::Kind::kHideBall:
      follows_ = false;
      trainer.hide_ball();
      return true;
  }
  return false;
}

void SimulatedHands::hold_ball_in_front(sim::Trainer& trainer) const {
  if (follows_) trainer.show_ball_in_front(ball_.ahead_m, ball_.left_m, ball_.height_m);
}

void observe_truth(const sim::SimBody& body, double start_time_s, Observation& o) {
  const auto truth = body.ground_truth();
  o.time_s = truth.time_s - start_time_s;
  o.x_m = truth.torso.position.x;
  o.y_m = truth.torso.position.y;
  o.heading_rad = std::atan2(truth.torso.rotation[3], truth.torso.rotation[0]);
  o.fallen = body.health() == hal::Health::kFault;
  o.ball_m = {truth.ball_position.x, truth.ball_position.y, truth.ball_position.z};
}

void observe_ball(const sim::SimBody& body, Observation& o) {
  const auto& at = body.ground_truth().ball_position;
  o.ball_m = {at.x, at.y, at.z};
}

}  // namespace klopfdog::study
