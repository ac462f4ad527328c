// What hal.hpp declares beside the Body interface: the names of its states and the
// lifecycle's one transition table.
#include <algorithm>
#include <cstring>
#include <string>

#include "klopfdog/robot/hal.hpp"

namespace klopfdog::hal {

const char* posture_name(Posture posture) {
  switch (posture) {
    case Posture::kStanding: return "standing";
    case Posture::kWalking: return "walking";
    case Posture::kSitting: return "sitting";
    case Posture::kLying: return "lying";
    case Posture::kMoving: return "moving";
  }
  return "unknown";
}

const char* health_name(Health health) {
  switch (health) {
    case Health::kUnconfigured: return "unconfigured";
    case Health::kConfigured: return "configured";
    case Health::kRunning: return "running";
    case Health::kStopped: return "stopped";
    case Health::kFault: return "fault";
    case Health::kShutDown: return "shut down";
  }
  return "unknown";
}

const char* result_code_name(ResultCode code) {
  switch (code) {
    case ResultCode::kSuccess: return "success";
    case ResultCode::kFailure: return "failure";
    case ResultCode::kError: return "error";
  }
  return "unknown";
}

const char* transition_name(Transition transition) {
  switch (transition) {
    case Transition::kConfigure: return "configure";
    case Transition::kStart: return "start";
    case Transition::kStop: return "stop";
    case Transition::kShutdown: return "shut down";
  }
  return "unknown";
}

namespace {

bool may_start_from(Transition transition, Health now) {
  switch (transition) {
    case Transition::kConfigure: return now == Health::kUnconfigured;
    case Transition::kStart: return now == Health::kConfigured || now == Health::kStopped;
    case Transition::kStop: return now == Health::kRunning || now == Health::kFault;
    case Transition::kShutdown: return now != Health::kShutDown;
  }
  return false;
}

}  // namespace

Result check_transition(Transition transition, Health now) {
  if (may_start_from(transition, now)) return Result::success();
  return Result::failure(std::string("cannot ") + transition_name(transition) + " a body that is " +
                         health_name(now));
}

Result Body::carry_out(Transition transition, Health after, Result (Body::*how)()) {
  if (Result refused = check_transition(transition, health_); !refused.ok()) return refused;
  Result result = (this->*how)();
  if (result.ok()) health_ = after;
  return result;
}

Result Body::configure() {
  return carry_out(Transition::kConfigure, Health::kConfigured, &Body::on_configure);
}
Result Body::start() {
  Result result = carry_out(Transition::kStart, Health::kRunning, &Body::on_start);
  if (result.ok()) fault_.clear();
  return result;
}
Result Body::stop() { return carry_out(Transition::kStop, Health::kStopped, &Body::on_stop); }
Result Body::shutdown() { return carry_out(Transition::kShutdown, Health::kShutDown, &Body::on_shutdown); }

Body::Body() { fault_.reserve(kFaultCapacity); }

void Body::set_fault(const char* why) noexcept {
  health_ = Health::kFault;
  fault_.assign(why, std::min(std::strlen(why), kFaultCapacity));
}

}  // namespace klopfdog::hal
