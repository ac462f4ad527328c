// klopfdog study-console: the experimenter's console for a study with people and a
// real (or emulated) dog. The person's hands are on the robot; the experimenter
// marks the subject, swaps behaviour sets in the study brain (klopfdog brain
// --study-sets) and marks each trial's start and end on STUDY_TRIAL, at the body's
// clock. --log records every channel of the dog, so that klopfdog study-report
// makes the study's report from the session's log (docs/study.md).
#include <lcm/eventlog.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include "cli.hpp"
#include "klopfdog/bridge/channels.hpp"
#include "klopfdog/bridge/inbox.hpp"
#include "klopfdog/bridge/publisher.hpp"
#include "klopfdog/lcmt_trainer_command.hpp"
#include "klopfdog/study/experimenter.hpp"
#include "terminal.hpp"

namespace {

using namespace klopfdog;
using Clock = std::chrono::steady_clock;

const char* kUsage =
    "usage: klopfdog study-console --subject ID [--log SESSION.lcmlog] [--dog NAME] [--lcm-url URL]\n"
    "  The experimenter's console for a person training a real or emulated dog (klopfdog body\n"
    "  --backend ers7) whose brain runs with --study-sets. Keys (either case):\n"
    "    N / U  install the natural / unnatural behaviour set\n"
    "    F S B  start finding the US of forward / sit / backward (that behaviour alone; the trial\n"
    "           ends, found, when the dog does it)\n"
    "    T      start training with the set;  E  end the trial, done;  X  end it, failed;  q  quit\n"
    "  Marks go on STUDY_TRIAL; --log records every channel of the dog as an LCM log, which\n"
    "  klopfdog study-report turns into the study's CSV, plots and report.\n";

struct Options {
  int subject = -1;
  std::string log_path, dog, lcm_url;
};

Options parse(cli::Arguments& args) {
  Options o;
  const auto subject = args.option("subject", "");
  o.log_path = args.option("log", "");
  o.dog = args.option("dog", "");
  o.lcm_url = args.option("lcm-url", "");
  if (!args.positional().empty()) throw cli::UsageError("unexpected argument");
  if (subject.empty()) throw cli::UsageError("--subject ID is required: every mark names the subject");
  std::size_t used = 0;
  o.subject = std::stoi(subject, &used);
  if (used != subject.size() || o.subject < 0) throw cli::UsageError("--subject must be a whole number >= 0");
  if (!bridge::valid_dog_name(o.dog)) throw cli::UsageError("bad --dog name: use 1 to 32 of A-Z a-z 0-9 _ -");
  return o;
}

// Writes every message heard on the dog's channels, the console's own included,
// stamped with the time it arrived, as lcm-logger would.
class SessionRecorder {
 public:
  SessionRecorder(bridge::LcmTransport& transport, const std::string& path, const bridge::Channels& channels,
                  const std::string& dog)
      : transport_(transport),
        log_(lcm_eventlog_create(path.c_str(), "w")),
        sensor_frame_(channels.sensor_frame) {
    if (!log_) throw std::runtime_error("cannot write the LCM log " + path);
    const std::string pattern = dog.empty() ? "[^/]*" : dog + "/.*";
    subscription_ = lcm_subscribe(transport_.lcm(), pattern.c_str(), &SessionRecorder::on_message, this);
  }
  ~SessionRecorder() {
    if (subscription_) lcm_unsubscribe(transport_.lcm(), subscription_);
    lcm_eventlog_destroy(log_);
  }
  SessionRecorder(const SessionRecorder&) = delete;
  SessionRecorder& operator=(const SessionRecorder&) = delete;
  long long events() const { return events_; }
  // From now on no more sensor frames: what the brain answers to those recorded
  // still is, so the log ends with every frame's answer (a replay needs them).
  void stop_frames() { frames_stopped_ = true; }

 private:
  static void on_message(const lcm_recv_buf_t* buffer, const char* channel, void* self) {
    auto& recorder = *static_cast<SessionRecorder*>(self);
    if (recorder.frames_stopped_ && recorder.sensor_frame_ == channel) return;
    lcm_eventlog_event_t event{};
    event.eventnum = recorder.events_;
    event.timestamp = buffer->recv_utime;
    event.channellen = static_cast<std::int32_t>(std::strlen(channel));
    event.datalen = static_cast<std::int32_t>(buffer->data_size);
    event.channel = const_cast<char*>(channel);
    event.data = buffer->data;
    if (lcm_eventlog_write_event(recorder.log_, &event) == 0) ++recorder.events_;
  }

  bridge::LcmTransport& transport_;
  lcm_eventlog_t* log_;
  std::string sensor_frame_;
  lcm_subscription_t* subscription_ = nullptr;
  long long events_ = 0;
  bool frames_stopped_ = false;
};

// The console's requests and marks go on LCM; what it says goes to standard output.
class LcmOutput final : public study::ExperimenterOutput {
 public:
  LcmOutput(bridge::Publisher& publisher, const bridge::Channels& channels)
      : publisher_(publisher), channels_(channels) {}
  void select(const lcmt_brain_select& request) override {
    publisher_.publish(channels_.brain_select, request);
  }
  void mark(std::int64_t utime, const std::string& note) override {
    lcmt_trainer_command m{};
    m.utime = utime;
    m.schema_version = lcmt_trainer_command::SCHEMA_VERSION;
    m.kind = lcmt_trainer_command::KIND_HAND_AWAY;  // unused: on STUDY_TRIAL only the note counts
    m.note = note;
    publisher_.publish(channels_.study_trial, m);
  }
  // On a terminal the last line is the live status line: what is said goes above it.
  void say(const std::string& line) override {
    std::printf("%s%s\n", on_terminal ? "\r\x1b[K" : "", line.c_str());
    std::fflush(stdout);
  }
  void show_status(const std::string& status) {
    std::printf("\r\x1b[K%s", status.c_str());
    std::fflush(stdout);
  }
  bool on_terminal = false;

 private:
  bridge::Publisher& publisher_;
  const bridge::Channels& channels_;
};

int run(const Options& o) {
  const bridge::Channels channels(o.dog);
  bridge::LcmTransport transport(bridge::resolve_lcm_url(o.lcm_url));
  bridge::Publisher publisher(transport);
  std::unique_ptr<SessionRecorder> recorder;
  if (!o.log_path.empty())
    recorder = std::make_unique<SessionRecorder>(transport, o.log_path, channels, o.dog);
  LcmOutput output(publisher, channels);
  study::Experimenter experimenter(o.subject, KLOPFDOG_VERSION, output);
  bridge::Inbox<lcmt_sensor_frame> frames(
      &transport, channels.sensor_frame, [&](const lcmt_sensor_frame& f) { experimenter.on_update(f); }, {},
      "klopfdog study-console");
  bridge::Inbox<lcmt_brain_installed> answers(
      &transport, channels.brain_installed,
      [&](const lcmt_brain_installed& a) { experimenter.on_installed(a); }, {}, "klopfdog study-console");
  cli::RawTerminal terminal(false);
  output.on_terminal = terminal.active();
  auto next_status = Clock::now();
  output.say("klopfdog study-console: subject " + std::to_string(o.subject) + " on " + transport.url() +
             (recorder ? ", recording " + o.log_path : std::string()));
  experimenter.begin(Clock::now());
  for (bool quit = false; !quit && !cli::stop_requested;) {
    if (transport.handle(50) < 0) throw std::runtime_error("LCM failed on " + transport.url());
    for (int key = cli::read_key(); key >= 0 || key == cli::kEndOfInput; key = cli::read_key()) {
      if (key == 'q' || key == cli::kEndOfInput) {
        quit = true;
        break;
      }
      experimenter.key(key, Clock::now());
    }
    experimenter.tick(Clock::now());
    if (terminal.active() && Clock::now() >= next_status) {
      output.show_status(experimenter.status());
      next_status += std::chrono::milliseconds(250);
    }
  }
  if (recorder) recorder->stop_frames();
  const auto linger_until =
      Clock::now() + std::chrono::milliseconds(300);  // the last marks and answers come back
  while (Clock::now() < linger_until) transport.handle(20);
  if (experimenter.trial_running()) output.say("the running trial has no end mark: the report leaves it out");
  output.say(
      "klopfdog study-console: " + std::to_string(experimenter.trials_done()) + " trials" +
      (recorder ? ", " + std::to_string(recorder->events()) + " messages in " + o.log_path : std::string()) +
      "; dropped " + std::to_string(frames.counters().dropped() + answers.counters().dropped()) +
      " malformed or invalid messages");
  return cli::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  return cli::run_command("klopfdog study-console", kUsage, argc, argv, [](cli::Arguments& args) -> cli::Job {
    const auto options = parse(args);
    return [options] {
      cli::stop_on_signals();
      return run(options);
    };
  });
}
