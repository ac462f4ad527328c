// What a trainer (a person or a virtual subject) acts on and sees: the dog's
// sensors they can touch, the ball they can show, and what the dog is doing. The
// study asks everything it needs of the dog, ground truth included, through this
// interface; the simulated dog's arenas (study/sim: in process, or over LCM) implement it.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "klopfdog/bridge/brain_sink.hpp"
#include "klopfdog/core/brain_config.hpp"
#include "klopfdog/lcmt_sensor_frame.hpp"
#include "klopfdog/robot/actions.hpp"
#include "klopfdog/robot/hal.hpp"
#include "klopfdog/robot/stimuli.hpp"

namespace klopfdog::study {

// Where the trainer holds the ball, relative to the dog when it is shown.
struct BallPlacement {
  double ahead_m = 0.35;
  double left_m = 0.0;
  double height_m = 0.12;
  // A person luring the dog keeps the ball where it was, relative to the dog, as
  // the dog walks; otherwise the dog walks up to the ball and loses sight of it.
  bool follow = true;
};

// Ground truth and brain state after one 32 ms sensor update.
struct Observation {
  double time_s = 0.0;          // simulated time since the arena started
  std::int64_t utime = 0;       // the body's clock at the last sensor update, the time log marks carry
  double x_m = 0.0, y_m = 0.0;  // torso centre on the floor
  double heading_rad = 0.0;     // the torso's x axis, from world x
  hal::Posture posture = hal::Posture::kStanding;
  actions::Action body_action = actions::kNone;  // what the body is carrying out
  bool fallen = false;
  hal::Stimuli stimuli{};          // as the HAL derived them
  bool brain_stepped = false;      // the brain stepped on this update
  int selected = -1;               // the brain's selection at its last step (-1: none)
  std::array<double, 3> ball_m{};  // where the ball is, world frame (ground truth)
};

// Hears everything a trial's dog puts on the channels as it happens: each sensor
// update and, through the brain's sink, the brain's messages.
class ChannelRecorder : public bridge::BrainSink {
 public:
  virtual void sensor_update(const lcmt_sensor_frame& update) noexcept = 0;
};

// One act of the trainer's hands, as a value: arenas carry it out, a session log
// records it (as the lcmt_trainer_command of the same kind).
struct TrainerAct {
  enum class Kind { kPress, kRelease, kHandAtChest, kHandAway, kShowBall, kHideBall };
  Kind kind = Kind::kHandAway;
  hal::TouchSensor touch = hal::TouchSensor::kHead;  // what is pressed or released
  BallPlacement ball;                                // where the ball is shown
};

class Arena {
 public:
  virtual ~Arena() = default;
  virtual void act(const TrainerAct& act) = 0;
  void press(hal::TouchSensor touch) { act({TrainerAct::Kind::kPress, touch, {}}); }
  void release(hal::TouchSensor touch) { act({TrainerAct::Kind::kRelease, touch, {}}); }
  void hold_hand_at_chest() { act({TrainerAct::Kind::kHandAtChest, {}, {}}); }
  void remove_hand() { act({TrainerAct::Kind::kHandAway, {}, {}}); }
  void show_ball(const BallPlacement& placement) { act({TrainerAct::Kind::kShowBall, {}, placement}); }
  void hide_ball() { act({TrainerAct::Kind::kHideBall, {}, {}}); }
  // Lets one sensor update (32 ms) pass and returns what it showed.
  virtual const Observation& advance() = 0;
  virtual const Observation& observation() const = 0;
  // The brain's view, for traces: its input names, action names and live values.
  virtual const std::vector<std::string>& brain_inputs() const = 0;
  virtual const std::vector<std::string>& brain_actions() const = 0;
  virtual double activity(int neuron) const = 0;
  virtual double net_weight(int neuron, int input) const = 0;
  virtual double brain_input(int input) const = 0;  // the value of the last brain step
  // Swaps the behaviour set: the brain starts afresh with `brain`; the body carries on.
  virtual void install_brain(const core::BrainConfig& brain) = 0;
  // Sends every message of the dog's to `recorder` from now on (nullptr: none). False
  // when this arena cannot (its messages travel on LCM, where lcm-logger records them).
  virtual bool record(ChannelRecorder* recorder) = 0;

  void release_hands();  // every touch released, hand and ball away
  // Advances until `seconds` more have passed.
  void wait(double seconds);
};

// An arena around another that passes everything on to it: a wrapper (a trace, a
// session log) overrides only what it adds.
class ArenaWrapper : public Arena {
 public:
  explicit ArenaWrapper(Arena& inner) : inner_(inner) {}
  void act(const TrainerAct& act) override { inner_.act(act); }
  const Observation& advance() override { return inner_.advance(); }
  const Observation& observation() const override { return inner_.observation(); }
  const std::vector<std::string>& brain_inputs() const override { return inner_.brain_inputs(); }
  const std::vector<std::string>& brain_actions() const override { return inner_.brain_actions(); }
  double activity(int neuron) const override { return inner_.activity(neuron); }
  double net_weight(int neuron, int input) const override { return inner_.net_weight(neuron, input); }
  double brain_input(int input) const override { return inner_.brain_input(input); }
  void install_brain(const core::BrainConfig& brain) override { inner_.install_brain(brain); }
  bool record(ChannelRecorder* recorder) override { return inner_.record(recorder); }

 protected:
  Arena& inner_;
};

// The dog a trial runs on, made for it: the trial's brain configuration, its
// simulator seed and a name unique to the trial (for its channels, when it has any).
// study/sim's simulated_dog() makes the simulated dog's, in process or over LCM.
using ArenaFactory = std::function<std::unique_ptr<Arena>(const core::BrainConfig& brain,
                                                          std::uint64_t sim_seed, const std::string& trial)>;

}  // namespace klopfdog::study
