#include "klopfdog/robot/actions.hpp"

#include <string.h>

namespace klopfdog {
namespace actions {

namespace {
const char* const kActionNames[kActionCount] = {"none", "forward", "backward", "sit", "stand", "stop"};
const char* const kEventNames[] = {"started", "finished", "preempted", "refused"};
const char* const kBlockNames[kBlockCount] = {"",       "not running",    "fallen",
                                              "paused", "emergency stop", "unknown action"};
}  // namespace

ActionTiming default_timing() {
  ActionTiming timing;
  timing.walk_bout_s = 1.0;
  return timing;
}

const char* action_name(Action action) {
  return action >= 0 && action < kActionCount ? kActionNames[action] : "unknown";
}
const char* event_name(EventKind kind) {
  return kind >= kStarted && kind <= kRefused ? kEventNames[kind] : "unknown";
}
const char* block_name(Block reason) {
  return reason >= 0 && reason < kBlockCount ? kBlockNames[reason] : "unknown";
}

bool parse_action(const char* name, Action* action) {
  for (int a = 0; a < kActionCount; ++a) {
    if (strcmp(name, kActionNames[a]) == 0) {
      *action = static_cast<Action>(a);
      return true;
    }
  }
  return false;
}

ActionExecutor::ActionExecutor(motion::MotionGenerator& motion, const ActionTiming& timing)
    : motion_(&motion),
      timing_(timing),
      current_(kNone),
      finished_(true),
      block_(kNotBlocked),
      frame_(0),
      walk_until_frame_(0),
      walk_started_(false),
      event_head_(0),
      event_count_(0),
      dropped_events_(0) {}

motion::Motion ActionExecutor::motion_for(Action action, const motion::MotionGenerator& motion) {
  switch (action) {
    case kForward: return motion::kWalkForward;
    case kBackward: return motion::kWalkBackward;
    case kSit: return motion::kSit;
    case kStand: return motion::kStand;
    default: break;
  }
  /* stop (and a block) holds a posture where it is; only a walk becomes a stand. */
  const motion::Motion now = motion.current();
  return now == motion::kWalkForward || now == motion::kWalkBackward ? motion::kStand : now;
}

void ActionExecutor::command(Action action) {
  if (action < kNone || action >= kActionCount) {
    push(kRefused, kNone, kUnknownAction);
    return;
  }
  if (action == kNone) return;
  if (block_ != kNotBlocked) {
    push(kRefused, action, block_);
    return;
  }
  if (action == kForward || action == kBackward) walk_until_frame_ = frame_ + bout_frames();
  if (action == current_ && !finished_) return;
  if (!finished_ && current_ != kNone) push(kPreempted, current_, kNotBlocked);
  begin(action);
}

long ActionExecutor::bout_frames() const {
  return static_cast<long>(timing_.walk_bout_s * 1000.0 / ers7::kFrameMs + 0.5);
}

void ActionExecutor::begin(Action action) {
  current_ = action;
  walk_started_ = false;
  finished_ = false;
  motion_->request(motion_for(action, *motion_));
  push(kStarted, action, kNotBlocked);
}

void ActionExecutor::set_block(Block reason) {
  if (reason == block_) return;
  block_ = reason;
  if (reason == kNotBlocked) return;
  if (!finished_ && current_ != kNone) push(kPreempted, current_, reason);
  current_ = kStop;
  finished_ = false;
  motion_->request(motion_for(kStop, *motion_));
}

bool ActionExecutor::action_done() const {
  const bool walking = current_ == kForward || current_ == kBackward;
  if (walking && frame_ < walk_until_frame_) return false;
  return motion_->settled();
}

void ActionExecutor::next_frame(double targets[ers7::kJointCount]) {
  ++frame_;
  const bool walking = current_ == kForward || current_ == kBackward;
  // The bout's clock starts when the legs do: standing up from a sit comes first.
  if (walking && !walk_started_) {
    walk_started_ = motion_->walking();
    if (!walk_started_) walk_until_frame_ = frame_ + bout_frames();
  }
  if (walking && frame_ >= walk_until_frame_ && motion_->current() != motion::kStand)
    motion_->request(motion::kStand);
  motion_->next_frame(targets);
  if (!finished_ && action_done()) {
    finished_ = true;
    if (block_ == kNotBlocked) push(kFinished, current_, kNotBlocked);
  }
}

void ActionExecutor::push(EventKind kind, Action action, Block reason) {
  if (event_count_ == kEventCapacity) {
    event_head_ = (event_head_ + 1) % kEventCapacity;
    --event_count_;
    ++dropped_events_;
  }
  ActionEvent& slot = events_[(event_head_ + event_count_) % kEventCapacity];
  slot.kind = kind;
  slot.action = action;
  slot.reason = reason;
  slot.frame = frame_;
  ++event_count_;
}

bool ActionExecutor::pop_event(ActionEvent* event) {
  if (event_count_ == 0) return false;
  *event = events_[event_head_];
  event_head_ = (event_head_ + 1) % kEventCapacity;
  --event_count_;
  return true;
}

}  // namespace actions
}  // namespace klopfdog
