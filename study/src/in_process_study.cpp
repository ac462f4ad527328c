#include "klopfdog/study/in_process_study.hpp"

#include <cctype>

#include "klopfdog/core/config_file.hpp"

namespace klopfdog::study {

InProcessStudy::InProcessStudy(SessionLog& log, int subject, const std::string& study_sets_path,
                               std::string version)
    : log_(log),
      variants_(core::study_variants(core::load_study_sets(study_sets_path))),
      experimenter_(subject, std::move(version), *this) {
  experimenter_.begin(Experimenter::Clock::now());
}

bool InProcessStudy::key(int key) {
  return std::isupper(key) && experimenter_.key(key, Experimenter::Clock::now());
}

void InProcessStudy::watch(const Observation& now) {
  lcmt_sensor_frame frame{};
  frame.utime = log_.last_update_utime();
  frame.action = static_cast<std::int8_t>(now.body_action);
  experimenter_.on_update(frame);
}

std::string InProcessStudy::status() const {
  return experimenter_.status() + (said_.empty() ? "" : " | " + said_);
}

std::string InProcessStudy::us_of(const std::string& set, const std::string& action) const {
  const auto* variant = find(set, !action.empty(), action);
  return variant ? variant->us : std::string();
}

void InProcessStudy::select(const lcmt_brain_select& request) {
  lcmt_brain_installed answer{};
  answer.schema_version = lcmt_brain_installed::SCHEMA_VERSION;
  answer.utime = log_.last_update_utime();
  answer.request = request.request;
  answer.set = request.set;
  answer.phase = request.phase;
  answer.action = request.action;
  const auto* variant =
      find(request.set, request.phase == lcmt_brain_select::PHASE_FINDING_US, request.action);
  answer.accepted = variant != nullptr;
  if (variant) {
    log_.install_brain(variant->brain);
    answer.config = variant->config_file;
    answer.us = variant->us;
  } else {
    answer.reason = "no such set or behaviour in the study sets";
  }
  experimenter_.on_installed(answer);
}

// SessionLog stamps the mark with the sensor update the experimenter saw last.
void InProcessStudy::mark(std::int64_t, const std::string& note) { log_.mark(note); }

const core::StudyVariant* InProcessStudy::find(const std::string& set, bool finding,
                                               const std::string& action) const {
  for (const auto& v : variants_) {
    if (v.set == set && v.finding_us == finding && v.action == action) return &v;
  }
  return nullptr;
}

}  // namespace klopfdog::study
