// The experimenter's side of a study with people: which behaviour set the dog has,
// each trial's start and end, and the marks they leave in the session's log for
// klopfdog study-report (docs/study.md). No I/O here: keys, frames and the brain's
// answers come in, requests and marks go out through ExperimenterOutput, so the
// console for a real dog (klopfdog study-console) and klopfdog teach --study share it.
//
// Keys: N / U natural / unnatural set; F / S / B find the US of forward / sit /
// backward (that behaviour alone; ends by itself when the dog does it); T train
// with the set; E end the trial, done; X end it, failed.
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "klopfdog/lcmt_brain_installed.hpp"
#include "klopfdog/lcmt_brain_select.hpp"
#include "klopfdog/lcmt_sensor_frame.hpp"

namespace klopfdog::study {

class ExperimenterOutput {
 public:
  virtual ~ExperimenterOutput() = default;
  virtual void select(const lcmt_brain_select& request) = 0;           // to the study brain
  virtual void mark(std::int64_t utime, const std::string& note) = 0;  // a study mark, at the body's utime
  virtual void say(const std::string& line) = 0;                       // to the experimenter
};

class Experimenter {
 public:
  using Clock = std::chrono::steady_clock;
  // How long the brain has to answer a request before the console gives up on it.
  static constexpr auto kAnswerTimeout = std::chrono::seconds(2);

  Experimenter(int subject, std::string version, ExperimenterOutput& out);

  void begin(Clock::time_point now);         // installs the natural set's training brain
  bool key(int key, Clock::time_point now);  // false when the key means nothing here
  void on_update(const lcmt_sensor_frame& update);
  void on_installed(const lcmt_brain_installed& answer);
  void tick(Clock::time_point now);  // gives up on an unanswered request

  bool trial_running() const { return trial_.has_value(); }
  int trials_done() const { return trials_done_; }
  const std::string& set() const { return set_; }  // the set the brain last confirmed
  std::string status() const;

 private:
  struct Request {
    std::int64_t id = 0;
    std::string set, phase, action;  // phase "" = only install the set, no trial
    Clock::time_point sent;
  };
  struct Trial {
    std::string phase, action;
    std::int64_t started_utime = 0;
    bool armed = false;  // a finding trial ends on its behaviour only after a frame without it
  };
  void ask(const std::string& set, const std::string& phase, const std::string& action,
           Clock::time_point now);
  void end(bool success, const std::string& why);

  int subject_;
  std::string version_;
  ExperimenterOutput& out_;
  std::string set_ = "natural";
  std::int64_t next_request_ = 0;
  std::optional<Request> pending_;
  std::optional<Trial> trial_;
  std::int64_t body_utime_ = 0;
  int trials_done_ = 0;
};

}  // namespace klopfdog::study
