#include "participant_session.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <random>

#include "klopfdog/bridge/channels.hpp"
#include "klopfdog/bridge/publisher.hpp"
#include "klopfdog/bridge/transport.hpp"
#include "klopfdog/bridge/validate.hpp"
#include "klopfdog/core/config_file.hpp"
#include "klopfdog/sim/camera.hpp"
#include "klopfdog/sim/views.hpp"
#include "klopfdog/study/in_process_study.hpp"
#include "klopfdog/study/judge.hpp"
#include "klopfdog/study/session_log.hpp"
#include "klopfdog/study/sim_arena.hpp"

namespace klopfdog::web {

namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kRejoinWindow = std::chrono::minutes(1);
constexpr std::size_t kInboxLimit = 64;
constexpr int kUpdatesPerFrame = 2;  // 64 ms: about 15 pictures a second
constexpr double kBallHeightM = 0.13;
constexpr int kFramesPerCameraMessage = 3;  // CAMERA_IMAGE at about 5 a second: watchers need no more

enum class Step { kConsent, kInstructions, kFinding, kTraining, kTask, kDone };

const char* step_name(Step step) {
  switch (step) {
    case Step::kConsent: return "consent";
    case Step::kInstructions: return "instructions";
    case Step::kFinding: return "finding";
    case Step::kTraining: return "training";
    case Step::kTask: return "task";
    case Step::kDone: return "done";
  }
  return "done";
}

// A trial of the study: a behaviour sought with one set, or a training with it (action "").
struct Trial {
  std::string set, action;
};

std::string doing(const std::string& action) {
  if (action == "forward") return "go forward";
  if (action == "sit") return "sit down";
  return "go backward";
}

// The six behaviours in a random order of the participant's own (section 6.1.1), and
// the two trainings, natural first for even participants (counterbalanced).
std::vector<Trial> finding_order(int participant) {
  std::vector<Trial> trials;
  for (const char* set : {"natural", "unnatural"})
    for (const char* action : {"forward", "sit", "backward"}) trials.push_back({set, action});
  std::mt19937 order(static_cast<std::uint32_t>(2004 + participant));
  std::shuffle(trials.begin(), trials.end(), order);
  return trials;
}
std::vector<Trial> training_order(int participant) {
  if (participant % 2 == 0) return {{"natural", ""}, {"unnatural", ""}};
  return {{"unnatural", ""}, {"natural", ""}};
}

// Publishes every event of the session's log on LCM, the log's own bytes, and the
// camera's pictures for watchers (those stay out of the log: they are not the study's).
class LcmMirror final : public study::LogMirror {
 public:
  LcmMirror(const std::string& url, const std::string& dog) : channels_(dog) {
    if (url.empty()) return;
    transport_ = std::make_unique<bridge::LcmTransport>(url);
    publisher_ = std::make_unique<bridge::Publisher>(*transport_);
    bridge::prepare(picture_);
    picture_.format = "jpeg";
  }
  void written(const std::string& channel, const unsigned char* data, int size) noexcept override {
    if (transport_ && size >= 0) transport_->publish(channel, data, static_cast<std::size_t>(size));
  }
  void camera(std::int64_t utime, const cv::Size& size, const std::vector<unsigned char>& jpeg) {
    if (!publisher_ || jpeg.size() < 4 ||
        jpeg.size() > static_cast<std::size_t>(bridge::kCameraImageMaxBytes))
      return;
    picture_.utime = utime;
    picture_.width = static_cast<std::int16_t>(size.width);
    picture_.height = static_cast<std::int16_t>(size.height);
    picture_.data.assign(jpeg.begin(), jpeg.end());
    picture_.size = static_cast<std::int32_t>(jpeg.size());
    publisher_->publish(channels_.camera_image, picture_);
  }

 private:
  bridge::Channels channels_;
  std::unique_ptr<bridge::LcmTransport> transport_;
  std::unique_ptr<bridge::Publisher> publisher_;
  lcmt_camera_image picture_;
};

std::vector<unsigned char> jpeg(const cv::Mat& image) {
  std::vector<unsigned char> bytes;
  if (!image.empty()) cv::imencode(".jpg", image, bytes, {cv::IMWRITE_JPEG_QUALITY, 70});
  return bytes;
}

}  // namespace

struct ParticipantSession::Study {
  explicit Study(const SessionSetup& setup)
      : sim(study::SimArenaConfig{
            core::load_brain_config(std::string(KLOPFDOG_CONFIG_DIR) + "/natural-training.yaml"),
            static_cast<std::uint64_t>(setup.participant + 1), true}),
        mirror(setup.lcm_url, setup.dog),
        log(setup.log_path, sim, setup.dog, about(setup), &mirror),
        experimenter(log, setup.participant, setup.study_sets_path, KLOPFDOG_VERSION),
        outside(cv::Size{320, 240}),
        finding(finding_order(setup.participant)),
        training(training_order(setup.participant)),
        dog(setup.dog) {}

  static std::string about(const SessionSetup& s) {
    return "event=session;subject=" + std::to_string(s.participant) +
           ";source=web;version=" + KLOPFDOG_VERSION;
  }

  void apply(const Command& c);
  void update();
  void end_trial(bool success, const char* message);
  void finish();
  std::shared_ptr<LiveFrame> frame();
  std::string state_json();
  void title(std::string& title, std::string& instruction, std::vector<std::string>& buttons) const;
  const Trial* current() const {
    const auto& list = step == Step::kFinding ? finding : training;
    return index < list.size() ? &list[index] : nullptr;
  }

  study::SimArena sim;
  LcmMirror mirror;
  study::SessionLog log;
  study::InProcessStudy experimenter;
  sim::CameraRenderer outside;
  std::vector<Trial> finding, training;
  std::string dog;
  Step step = Step::kConsent;
  std::size_t index = 0;  // the trial within the phase
  bool live = false;      // that trial has begun
  std::optional<study::TaskJudge> judge;
  std::string message;
  std::array<bool, hal::kTouchSensorCount> touched{};
  bool chest = false, ball = false;
  bool finished = false;
  long long frames = 0;
};

void ParticipantSession::Study::apply(const Command& c) {
  using K = Command::Kind;
  switch (c.kind) {
    case K::kPress:
    case K::kRelease: {
      const bool on = c.kind == K::kPress;
      auto& held = touched[static_cast<std::size_t>(c.touch)];
      if (held == on) return;
      held = on;
      on ? log.press(c.touch) : log.release(c.touch);
      return;
    }
    case K::kChest:
      if (chest == c.on) return;
      chest = c.on;
      c.on ? log.hold_hand_at_chest() : log.remove_hand();
      return;
    case K::kBall:
      ball = c.on;
      c.on ? log.show_ball({c.ahead_m, c.left_m, kBallHeightM, true}) : log.hide_ball();
      return;
    case K::kReleaseAll:
      touched.fill(false);
      chest = ball = false;
      log.release_hands();
      return;
    case K::kConsent:
      if (step == Step::kConsent) step = Step::kInstructions;
      return;
    case K::kBegin: break;
    case K::kGiveUp:
      if (live) end_trial(false, "You gave up on that one. On to the next.");
      return;
    case K::kTask:
      if (step == Step::kTraining && live) {
        apply({K::kReleaseAll});
        judge.emplace(sim.observation());
        step = Step::kTask;
        message.clear();
      }
      return;
  }
  if (step == Step::kInstructions) {
    step = Step::kFinding;
    return;
  }
  const Trial* trial = current();
  if (live || !trial || (step != Step::kFinding && step != Step::kTraining)) return;
  experimenter.key(trial->set == "natural" ? 'N' : 'U');
  const char key = trial->action.empty()        ? 'T'
                   : trial->action == "forward" ? 'F'
                   : trial->action == "sit"     ? 'S'
                                                : 'B';
  experimenter.key(key);
  live = experimenter.trial_running();
  message = live ? "" : "The dog is not ready yet; press Begin again.";
}

// Ends the running trial: marks it, lets go of everything and moves to the next.
void ParticipantSession::Study::end_trial(bool success, const char* text) {
  if (experimenter.trial_running()) experimenter.key(success ? 'E' : 'X');
  apply({Command::Kind::kReleaseAll});
  live = false;
  judge.reset();
  message = text;
  if (step == Step::kTask) step = Step::kTraining;
  ++index;
  if (step == Step::kFinding && index >= finding.size()) {
    step = Step::kTraining;
    index = 0;
  } else if (step == Step::kTraining && index >= training.size()) {
    step = Step::kDone;
  }
}

void ParticipantSession::Study::update() {
  const auto& now = log.advance();
  experimenter.watch(now);
  if (step == Step::kFinding && live && !experimenter.trial_running()) {
    end_trial(true, "Found it! On to the next.");
  } else if (step == Step::kTask && judge) {
    judge->observe(now);
    if (judge->done()) {
      end_trial(true, "The task is done. Well trained!");
    } else if (judge->failed()) {
      message =
          "That did not count: " + judge->verdict().reason + ". Train some more, then start the task again.";
      judge.reset();
      step = Step::kTraining;
    }
  }
}

void ParticipantSession::Study::finish() {
  if (finished) return;
  finished = true;
  if (live && experimenter.trial_running()) experimenter.key('X');
  live = false;
  log.finish();
}

void ParticipantSession::Study::title(std::string& title, std::string& instruction,
                                      std::vector<std::string>& buttons) const {
  const Trial* trial = current();
  const auto count = [&](const std::vector<Trial>& list) {
    return std::to_string(index + 1) + " of " + std::to_string(list.size());
  };
  switch (step) {
    case Step::kConsent:
      title = "Before we start";
      instruction =
          "This study records what you do with the simulated dog (which sensors you touch and when, the "
          "ball) and "
          "what the dog does, with the times. It records no name and nothing about your computer.";
      buttons = {"consent"};
      return;
    case Step::kInstructions:
      title = "How this works";
      instruction =
          "This is a robot dog. You can press and hold its head, the three buttons on its back and its chin, "
          "hold your hand at its chest, and show it a pink ball. First you find out, six times, what makes "
          "the "
          "dog do a behaviour. Then you teach it to obey its back buttons.";
      buttons = {"begin"};
      return;
    case Step::kFinding:
      title = "Finding " + count(finding) + ": make the dog " + doing(trial->action);
      instruction = live ? "Try its head, back, chin, chest and the ball until the dog does it."
                         : "Press Begin, then find out what makes the dog " + doing(trial->action) + ".";
      buttons = live ? std::vector<std::string>{"give_up"} : std::vector<std::string>{"begin"};
      return;
    case Step::kTraining:
      title = "Training " + count(training) + ": teach the dog its back buttons";
      instruction =
          "Front button: go forward. Middle: sit down. Rear: go backward. Hold a button and, while you hold "
          "it, "
          "make the dog do that behaviour the way you found. After a few times the button alone will do." +
          std::string(live ? " When the buttons work, start the task." : " Press Begin.");
      buttons = live ? std::vector<std::string>{"task", "give_up"} : std::vector<std::string>{"begin"};
      return;
    case Step::kTask:
      title = "The task";
      instruction =
          "With the back buttons only: make the dog go forward a little, sit down there, then go backward to "
          "about where it started.";
      buttons = {"give_up"};
      return;
    case Step::kDone:
      title = "Thank you";
      instruction = "That was all. You can close this page.";
      return;
  }
}

std::string ParticipantSession::Study::state_json() {
  const auto& o = sim.observation();
  nlohmann::json state{{"t", "state"},
                       {"time_s", o.time_s},
                       {"step", step_name(step)},
                       {"trial", index + 1},
                       {"trials", (step == Step::kFinding ? finding : training).size()},
                       {"action", actions::action_name(o.body_action)},
                       {"posture", hal::posture_name(o.posture)},
                       {"message", message},
                       {"dog", dog}};
  std::string heading, instruction;
  std::vector<std::string> buttons;
  title(heading, instruction, buttons);
  const Trial* trial = current();
  const bool in_trial = trial && (step == Step::kFinding || step == Step::kTraining || step == Step::kTask);
  state["goal"] = in_trial && step == Step::kFinding ? trial->action : "";
  state["set"] = in_trial ? trial->set : "";
  state["title"] = heading;
  state["instruction"] = instruction;
  state["buttons"] = buttons;
  auto& held = state["held"];
  for (int t = 0; t < hal::kTouchSensorCount; ++t)
    held[hal::touch_sensor_name(static_cast<hal::TouchSensor>(t))] = touched[static_cast<std::size_t>(t)];
  held["chest"] = chest;
  held["ball"] = ball;
  auto& stimuli = state["stimuli"];
  for (int s = 0; s < hal::kStimulusCount; ++s)
    stimuli[std::string(hal::kStimulusNames[static_cast<std::size_t>(s)])] =
        o.stimuli[static_cast<std::size_t>(s)];
  state["inputs"] = sim.brain_inputs();
  state["actions"] = sim.brain_actions();
  auto weights = nlohmann::json::array(), activity = nlohmann::json::array();
  for (std::size_t n = 0; n < sim.brain_actions().size(); ++n) {
    auto row = nlohmann::json::array();
    for (std::size_t i = 0; i < sim.brain_inputs().size(); ++i)
      row.push_back(sim.net_weight(static_cast<int>(n), static_cast<int>(i)));
    weights.push_back(row);
    activity.push_back(sim.activity(static_cast<int>(n)));
  }
  state["weights"] = weights;
  state["activity"] = activity;
  return state.dump();
}

std::shared_ptr<LiveFrame> ParticipantSession::Study::frame() {
  auto f = std::make_shared<LiveFrame>();
  f->state_json = state_json();
  const cv::Mat& camera = sim.body().camera_image();
  f->camera_jpeg = jpeg(camera);
  if (++frames % kFramesPerCameraMessage == 0)
    mirror.camera(sim.observation().utime, camera.size(), f->camera_jpeg);
  f->outside_jpeg = jpeg(outside.render(sim::third_person_scene(sim.body())));
  return f;
}

ParticipantSession::ParticipantSession(const SessionSetup& setup, FrameSink sink)
    : sink_(std::move(sink)), study_(std::make_unique<Study>(setup)) {
  status_.step = "consent";
  thread_ = std::thread([this] { run(); });
}

ParticipantSession::~ParticipantSession() { end(); }

bool ParticipantSession::post(const Command& command) {
  std::lock_guard lock(mutex_);
  if (inbox_.size() >= kInboxLimit) return false;
  inbox_.push_back(command);
  return true;
}

void ParticipantSession::connected(bool yes) {
  std::lock_guard lock(mutex_);
  connected_ = yes;
  if (yes) {
    disconnected_at_.reset();
    return;
  }
  disconnected_at_ = Clock::now();
  inbox_.push_back({Command::Kind::kGiveUp});  // the trial ends cleanly, as failed
  inbox_.push_back({Command::Kind::kReleaseAll});
}

void ParticipantSession::end() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

SessionStatus ParticipantSession::status() const {
  std::lock_guard lock(mutex_);
  return status_;
}

// The session's clock: one sensor update per 32 ms of wall time. A machine that falls
// more than half a second behind lets the dog's time slip rather than race to catch up.
void ParticipantSession::run() noexcept {
  auto& s = *study_;
  auto start = Clock::now();
  std::vector<Command> commands;
  for (long long updates = 0; !stop_ && s.step != Step::kDone; ++updates) {
    bool abandoned = false;
    {
      std::lock_guard lock(mutex_);
      commands.swap(inbox_);
      abandoned = !connected_ && disconnected_at_ && Clock::now() - *disconnected_at_ > kRejoinWindow;
    }
    if (abandoned) break;
    try {
      for (const auto& c : commands) s.apply(c);
      commands.clear();
      s.update();
      if (updates % kUpdatesPerFrame == 0) sink_(s.frame());
    } catch (const std::exception& e) {
      std::lock_guard lock(mutex_);
      status_.error = e.what();
      break;
    }
    {
      std::lock_guard lock(mutex_);
      status_.step = step_name(s.step);
      status_.time_s = s.sim.observation().time_s;
    }
    auto due = start + std::chrono::duration_cast<Clock::duration>(
                           std::chrono::duration<double>(s.sim.observation().time_s));
    if (const auto now = Clock::now(); now - due > std::chrono::milliseconds(500)) {
      start += now - due;
      due = now;
    }
    std::this_thread::sleep_until(due);
  }
  std::string error;
  try {
    s.finish();
    sink_(s.frame());  // the last picture: "done", or where it stopped
  } catch (const std::exception& e) {
    error = e.what();
  }
  std::lock_guard lock(mutex_);
  status_.step = step_name(s.step);
  status_.finished = true;
  if (!error.empty()) status_.error = error;
}

}  // namespace klopfdog::web
