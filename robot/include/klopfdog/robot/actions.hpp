/* What an action means: the one place that defines how long each action lasts,
 * when it counts as finished, what preempts it and what the dog does when nothing
 * is selected. The brain, the trainers and the task's judge all rely on it, and
 * the robot runs this same code (C++98, no heap allocation). docs/hal.md explains it.
 *
 *   forward, backward  walk for a bout of walk_bout_s after the latest command (the
 *                      bout's clock starts once the legs walk); a repeated command
 *                      extends the bout. Finished when the bout has
 *                      run out and the dog stands still again.
 *   sit                sit down and stay sitting until another action comes.
 *                      Finished once seated.
 *   stand              stand up (from sitting or lying) and stay. Finished once standing.
 *   stop               halt: a walk winds down to a stand at once; a posture is held
 *                      where it is. Finished once still.
 *   none               no new action: whatever runs carries on by its own rules, so
 *                      a walk bout runs out and the dog then stands still.
 *
 * A different action preempts the running one at once (event kPreempted for the
 * old, kStarted for the new); the motion module routes the body through safe poses
 * (a sitting dog stands before it walks). Repeating the running action starts
 * nothing new. While the body is blocked (not running, fallen, paused, emergency
 * stop) every command is refused with that reason and the dog holds still. */
#ifndef KLOPFDOG_ROBOT_ACTIONS_HPP
#define KLOPFDOG_ROBOT_ACTIONS_HPP

#include "klopfdog/robot/motion.hpp"

namespace klopfdog {
namespace actions {

enum Action { kNone = 0, kForward, kBackward, kSit, kStand, kStop, kActionCount };

/* The actions a brain may drive a body with, which are also the three the study asks
 * a subject for: one list, in the task's order. */
enum { kBrainActionCount = 3 };
static const Action kBrainActions[kBrainActionCount] = {kForward, kSit, kBackward};

enum EventKind { kStarted = 0, kFinished, kPreempted, kRefused };

enum Block { kNotBlocked = 0, kNotRunning, kFallen, kPaused, kEmergencyStop, kUnknownAction, kBlockCount };

struct ActionEvent {
  EventKind kind;
  Action action;
  Block reason; /* why a command was refused; kNotBlocked otherwise */
  long frame;   /* the executor's 8 ms frame count when it happened */
};

struct ActionTiming {
  double walk_bout_s;
};

ActionTiming default_timing(); /* a walk bout of 1.0 s */

const char* action_name(Action action);
const char* event_name(EventKind kind);
const char* block_name(Block reason);
/* Parses an action name; returns false for an unknown one. */
bool parse_action(const char* name, Action* action);

class ActionExecutor {
 public:
  explicit ActionExecutor(motion::MotionGenerator& motion, const ActionTiming& timing = default_timing());

  /* A command from the brain or the trainer; any number per frame, the last wins. */
  void command(Action action);
  /* The body's state: while blocked, commands are refused and the dog holds still.
   * Entering a block halts a running action (reported as preempted). */
  void set_block(Block reason);
  Block block() const { return block_; }

  /* Advances one 8 ms frame: runs the motion module and writes its joint targets. */
  void next_frame(double targets[ers7::kJointCount]);

  Action current() const { return current_; }
  bool finished() const { return finished_; }
  long frame() const { return frame_; }
  const motion::MotionGenerator& motion() const { return *motion_; }

  /* Events since the last call, oldest first; a full queue drops the oldest. */
  bool pop_event(ActionEvent* event);
  long dropped_events() const { return dropped_events_; }

 private:
  enum { kEventCapacity = 32 };
  void begin(Action action);
  void push(EventKind kind, Action action, Block reason);
  bool action_done() const;
  long bout_frames() const;
  static motion::Motion motion_for(Action action, const motion::MotionGenerator& motion);

  motion::MotionGenerator* motion_;
  ActionTiming timing_;
  Action current_;
  bool finished_;
  Block block_;
  long frame_;
  long walk_until_frame_;
  bool walk_started_;
  ActionEvent events_[kEventCapacity];
  int event_head_;
  int event_count_;
  long dropped_events_;
};

}  // namespace actions
}  // namespace klopfdog

#endif
