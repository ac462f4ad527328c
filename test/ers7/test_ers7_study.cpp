// Study mode with a person and the emulated ERS-7, every part a process of its own:
// klopfdog ers7-emulator (the person's hands on its --trainer-stdin), klopfdog body
// --backend ers7, a study brain (klopfdog brain --study-sets) and the experimenter's
// console (klopfdog study-console, its keys on standard input) recording the
// session. The experimenter swaps sets and marks trials; the session's log then gives
// study-report's rows and report, and replays bit for bit through a fresh study brain.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>

#include "../bridge/lcm_test_support.hpp"
#include "piped_child.hpp"

using namespace klopfdog;
using namespace std::chrono_literals;

namespace {

constexpr std::int8_t kSitting = static_cast<std::int8_t>(hal::Posture::kSitting);

std::string bin(const char* name) { return std::string(KLOPFDOG_BIN_DIR) + "/" + name; }

// The body's frames on LCM, and a way to talk to the study brain as a stranger would.
class Watcher : public test::BodyWatcher {
 public:
  explicit Watcher(const std::string& url)
      : BodyWatcher(url),
        answers_(&transport(), channels().brain_installed,
                 [this](const lcmt_brain_installed& a) { answer_ = a; }),
        heartbeats_(&transport(), channels().brain_heartbeat,
                    [this](const lcmt_heartbeat& h) { heartbeat_ = h; }) {}
  void send_raw(const std::string& channel, const std::vector<std::uint8_t>& bytes) {
    lcm_publish(transport().lcm(), channel.c_str(), bytes.data(), static_cast<unsigned>(bytes.size()));
  }
  void select(std::int64_t request, const std::string& set) {
    lcmt_brain_select m;
    bridge::prepare(m);
    m.request = request;
    m.set = set;
    publisher().publish(channels().brain_select, m);
  }
  const std::optional<lcmt_brain_installed>& answer() const { return answer_; }
  const std::optional<lcmt_heartbeat>& heartbeat() const { return heartbeat_; }

 private:
  std::optional<lcmt_brain_installed> answer_;
  std::optional<lcmt_heartbeat> heartbeat_;
  bridge::Inbox<lcmt_brain_installed> answers_;
  bridge::Inbox<lcmt_heartbeat> heartbeats_;
};

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST(Ers7Study, TheExperimenterSwapsSetsAndMarksTrialsAndTheLogGivesTheReport) {
  const auto dir = test::temp_dir("ers7-study");
  const std::string key_file = (dir / "link.key").string();
  const std::string log = (dir / "session.lcmlog").string();
  std::ofstream(key_file) << "# test key\n00112233445566778899aabbccddeeff0123456789abcdef0123456789abcdef\n";
  const auto url = test::test_url(7741);
  const auto sets = test::config_path("study-sets.yaml");
  test::PipedChild emulator({bin("klopfdog-ers7-emulator"), "--port", "0", "--key-file", key_file,
                             "--no-camera", "--trainer-stdin"});
  ASSERT_TRUE(emulator.started());
  const auto port = emulator.wait_for(std::regex(R"(listening on 127\.0\.0\.1:(\d+))"), 10s);
  ASSERT_TRUE(port.has_value());
  Watcher watcher(url);
  test::Child brain({test::brain_binary(), "--study-sets", sets, "--lcm-url", url});
  test::Child body({bin("klopfdog-body"), "--backend", "ers7", "--robot", "127.0.0.1:" + *port, "--key-file",
                    key_file, "--camera-fps", "0", "--lcm-url", url});
  ASSERT_TRUE(brain.started() && body.started());
  ASSERT_TRUE(watcher.wait_for([&] { return watcher.posture() == 0; }, 15s))
      << "no standing dog on SENSOR_FRAME";

  test::PipedChild console({bin("klopfdog-study-console"), "--subject", "5", "--log", log, "--lcm-url", url});
  ASSERT_TRUE(console.started());
  const auto said = [&](const char* pattern, std::chrono::milliseconds timeout = 5s) {
    return console.wait_for(std::regex(pattern), timeout).has_value();
  };
  const auto hands = [&](const char* line) { emulator.write_line(line); };
  const auto keys = [&](const char* text) { console.write_line(text); };
  ASSERT_TRUE(said(R"(installed the natural set \(natural-training\.yaml, US ball\+chin\+chest\))"));

  // Finding sit's US with the natural set: the back, which the person presses.
  keys("S");
  ASSERT_TRUE(said(R"(trial 1 started: finding_us sit, natural set \(natural\.yaml, US back\))"));
  watcher.pass(500ms);
  hands("press back_middle");
  EXPECT_TRUE(said(R"(trial 1 ended done after [0-9.]+ s: the dog did sit)", 6s));
  hands("release back_middle");
  EXPECT_TRUE(watcher.wait_for([&] { return watcher.posture() == kSitting; }, 4s));

  // The unnatural set, swapped at run time: the chest now walks the dog forward.
  keys("U");
  ASSERT_TRUE(said(R"(installed the unnatural set \(unnatural\.yaml, US chest\+head\+ball\))"));
  hands("hand_at_chest");
  EXPECT_TRUE(watcher.wait_for([&] { return watcher.action() == actions::kForward; }, 5s))
      << "with the unnatural set the chest means forward";
  hands("hand_away");
  watcher.pass(1500ms);

  // Training the unnatural set: back_front paired with the head (sit's US there).
  keys("T");
  ASSERT_TRUE(said(R"(trial 2 started: training task, unnatural set)"));
  for (int i = 0; i < 3; ++i) {
    hands("press back_front");
    watcher.pass(200ms);
    hands("press head");
    watcher.pass(1000ms);
    hands("release head");
    hands("release back_front");
    watcher.pass(1500ms);
  }
  hands("hand_at_chest");  // up and walking, so that the button's sit shows
  EXPECT_TRUE(watcher.wait_for([&] { return watcher.action() == actions::kForward; }, 5s));
  hands("hand_away");
  watcher.pass(1500ms);
  hands("press back_front");
  EXPECT_TRUE(watcher.wait_for([&] { return watcher.posture() == kSitting; }, 6s))
      << "back_front alone sits the dog";
  hands("release back_front");
  keys("E");
  ASSERT_TRUE(said(R"(trial 2 ended done)"));

  // A stranger's requests: garbage is counted and dropped, an unknown set refused.
  watcher.send_raw(watcher.channels().brain_select, {0xde, 0xad, 0xbe, 0xef});
  watcher.select(9000, "sporty");
  EXPECT_TRUE(watcher.wait_for([&] { return watcher.answer() && watcher.answer()->request == 9000; }, 3s));
  EXPECT_FALSE(watcher.answer()->accepted);
  EXPECT_EQ(watcher.answer()->set, "unnatural") << "the running set goes on";
  EXPECT_TRUE(watcher.wait_for(
      [&] { return watcher.heartbeat() && watcher.heartbeat()->dropped_malformed >= 1; }, 3s));

  // A finding trial the experimenter gives up on.
  keys("F");
  ASSERT_TRUE(said(R"(trial 3 started: finding_us forward, unnatural set \(unnatural\.yaml, US chest\))"));
  watcher.pass(1500ms);
  keys("X");
  ASSERT_TRUE(said(R"(trial 3 ended failed)"));
  keys("q");
  ASSERT_TRUE(said(R"(study-console: 3 trials, [0-9]+ messages in)"));
  EXPECT_TRUE(brain.running());
  EXPECT_TRUE(body.running());

  // The report from the session's log.
  const auto report = dir / "report";
  std::string output;
  ASSERT_EQ(
      test::run_command(bin("klopfdog-study-report") + " --out " + report.string() + " " + log, &output), 0)
      << output;
  const auto csv = read_file(report / "trials.csv");
  EXPECT_TRUE(
      std::regex_search(csv, std::regex(",5,0,unnatural,finding_us,1,natural,sit,back,natural\\.yaml,0,1,")))
      << csv;
  EXPECT_TRUE(
      std::regex_search(csv, std::regex(",5,0,unnatural,training,1,unnatural,task,chest\\+head\\+ball,"
                                        "unnatural\\.yaml,0,1,")))
      << csv;
  EXPECT_TRUE(std::regex_search(
      csv, std::regex(",5,0,unnatural,finding_us,2,unnatural,forward,chest,unnatural\\.yaml,0,0,")))
      << csv;
  EXPECT_NE(read_file(report / "report.md").find("People"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(report / "fig8.png"));

  // Its brain states, of three shapes as the sets were swapped, plot by name.
  ASSERT_EQ(
      test::run_command(
          bin("klopfdog-plot-brain") + " --log " + log + " --out " + (dir / "brain.png").string(), &output),
      0)
      << output;
  EXPECT_GT(std::filesystem::file_size(dir / "brain.png"), 10000u);

  // The session replays bit for bit, set swaps included.
  ASSERT_EQ(test::run_command(
                test::brain_binary() + " --study-sets " + sets + " --replay " + log + " --check", &output),
            0)
      << output;
  EXPECT_NE(output.find("identical to the log"), std::string::npos) << output;
  std::filesystem::remove_all(dir);
}

TEST(Ers7Study, TheConsoleSaysSoWhenNoStudyBrainAnswers) {
  test::PipedChild console(
      {bin("klopfdog-study-console"), "--subject", "1", "--lcm-url", test::test_url(7742)});
  ASSERT_TRUE(console.started());
  EXPECT_TRUE(console.wait_for(
      std::regex(R"(no study brain answered request 0 \(is klopfdog brain --study-sets running)"), 6s));
  console.write_line("q");
  EXPECT_TRUE(console.wait_for(std::regex(R"(study-console: 0 trials)"), 3s));
}
