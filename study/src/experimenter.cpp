#include "klopfdog/study/experimenter.hpp"

#include <cctype>
#include <cstdio>

#include "klopfdog/robot/actions.hpp"
#include "klopfdog/study/study_marks.hpp"

namespace klopfdog::study {

namespace {

std::string seconds(std::int64_t us) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f s", static_cast<double>(us) * 1e-6);
  return text;
}

}  // namespace

Experimenter::Experimenter(int subject, std::string version, ExperimenterOutput& out)
    : subject_(subject), version_(std::move(version)), out_(out) {}

void Experimenter::begin(Clock::time_point now) { ask(set_, "", "", now); }

bool Experimenter::key(int key, Clock::time_point now) {
  switch (std::toupper(key)) {
    case 'N': ask("natural", "", "", now); return true;
    case 'U': ask("unnatural", "", "", now); return true;
    case 'F': ask(set_, "finding_us", "forward", now); return true;
    case 'S': ask(set_, "finding_us", "sit", now); return true;
    case 'B': ask(set_, "finding_us", "backward", now); return true;
    case 'T': ask(set_, "training", "task", now); return true;
    case 'E': end(true, "the experimenter ended it"); return true;
    case 'X': end(false, "the experimenter marked a failure"); return true;
    default: return false;
  }
}

// A new set or trial ends the running trial as failed, since its brain is replaced.
void Experimenter::ask(const std::string& set, const std::string& phase, const std::string& action,
                       Clock::time_point now) {
  end(false, "replaced by a new request");
  lcmt_brain_select request;
  request.utime = body_utime_;
  request.schema_version = lcmt_brain_select::SCHEMA_VERSION;
  request.request = next_request_++;
  request.set = set;
  request.phase =
      phase == "finding_us" ? lcmt_brain_select::PHASE_FINDING_US : lcmt_brain_select::PHASE_TRAINING;
  request.action = phase == "finding_us" ? action : "";
  pending_ = Request{request.request, set, phase, action, now};
  out_.select(request);
}

void Experimenter::on_installed(const lcmt_brain_installed& answer) {
  if (!pending_ || answer.request != pending_->id) return;  // another console's, or a stale answer
  const Request request = *pending_;
  pending_.reset();
  if (!answer.accepted) {
    out_.say("the brain refused " + request.set + " " +
             (request.phase.empty() ? "training" : request.action) + ": " + answer.reason +
             "; it runs on with " + answer.set);
    return;
  }
  set_ = answer.set;
  if (request.phase.empty()) {
    out_.say("installed the " + set_ + " set (" + answer.config + ", US " + answer.us + ")");
    return;
  }
  if (answer.utime <= 0) {
    out_.say("no trial: the brain has seen no sensor frame yet (is the body running?)");
    return;
  }
  trial_ = Trial{request.phase, request.action, answer.utime, false};
  out_.mark(answer.utime, study::start_mark({subject_, request.phase, set_, request.action, answer.us,
                                             answer.config, version_}));
  out_.say("trial " + std::to_string(trials_done_ + 1) + " started: " + request.phase + " " + request.action +
           ", " + set_ + " set (" + answer.config + ", US " + answer.us + ") at " + seconds(answer.utime));
}

void Experimenter::on_update(const lcmt_sensor_frame& frame) {
  body_utime_ = frame.utime;
  if (!trial_ || trial_->phase != "finding_us" || frame.utime < trial_->started_utime) return;
  actions::Action wanted = actions::kNone;
  actions::parse_action(trial_->action.c_str(), &wanted);
  if (frame.action != static_cast<std::int8_t>(wanted))
    trial_->armed = true;
  else if (trial_->armed)
    end(true, "the dog did " + trial_->action);
}

void Experimenter::end(bool success, const std::string& why) {
  if (!trial_) return;
  out_.mark(body_utime_, study::end_mark(success));
  out_.say("trial " + std::to_string(trials_done_ + 1) + " ended " + (success ? "done" : "failed") +
           " after " + seconds(body_utime_ - trial_->started_utime) + ": " + why);
  trial_.reset();
  ++trials_done_;
}

void Experimenter::tick(Clock::time_point now) {
  if (!pending_ || now - pending_->sent < kAnswerTimeout) return;
  out_.say("no study brain answered request " + std::to_string(pending_->id) +
           " (is klopfdog brain --study-sets running on the same --dog and --lcm-url?)");
  pending_.reset();
}

std::string Experimenter::status() const {
  std::string text = "study: subject " + std::to_string(subject_) + ", set " + set_ + ", ";
  if (pending_) return text + "waiting for the brain";
  if (!trial_) return text + "no trial running (" + std::to_string(trials_done_) + " done)";
  return text + "trial " + trial_->phase + " " + trial_->action + ": " +
         seconds(body_utime_ - trial_->started_utime);
}

}  // namespace klopfdog::study
