// The whole chain as separate processes: brain <-> LCM <-> klopfdog body --backend ers7
// <-> TCP (through the fault proxy) <-> klopfdog ers7-emulator (the OPEN-R object on the
// stand-in) <-> the ODE dog. A trainer (the emulator's --trainer-stdin hands) conditions
// the dog; the button alone makes it sit; the hand at the chest walks it backward; a
// forged "sit" from a third process is ignored; a cut link halts it within 500 ms; after
// the link comes back it walks on and still knows what it learned.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>

#include "../bridge/lcm_test_support.hpp"
#include "fault_proxy.hpp"
#include "klopfdog/lcmt_link_health.hpp"
#include "piped_child.hpp"

using namespace klopfdog;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

namespace {

constexpr std::int8_t kSitting = static_cast<std::int8_t>(hal::Posture::kSitting);

// Watches the body's frames and link health on LCM.
class Observer : public test::BodyWatcher {
 public:
  explicit Observer(const std::string& url)
      : BodyWatcher(url),
        health_(lcm_subscribe(transport().lcm(), channels().link_health.c_str(), &Observer::on_link_health,
                              this)) {}
  ~Observer() override { lcm_unsubscribe(transport().lcm(), health_); }
  const std::optional<lcmt_link_health>& link() const { return link_; }

 private:
  std::optional<lcmt_link_health> link_;
  lcm_subscription_t* health_;

  // LINK_HEALTH is for people and tests, not the brain: decoded directly, no inbox.
  static void on_link_health(const lcm_recv_buf_t* buffer, const char*, void* self) {
    lcmt_link_health message;
    if (message.decode(buffer->data, 0, static_cast<int>(buffer->data_size)) > 0) {
      static_cast<Observer*>(self)->link_ = message;
    }
  }
};

struct MotionLine {
  Clock::time_point at;  // the emulator's monotonic stamp: the same clock as ours
  std::string action;
  bool walking;
};

std::vector<MotionLine> motion_lines(test::PipedChild& emulator) {
  static const std::regex pattern(R"(motion t_us=(\d+) action=(\w+) walking=(\d))");
  std::vector<MotionLine> out;
  for (const auto& line : emulator.lines()) {
    std::smatch m;
    if (!std::regex_search(line.text, m, pattern)) continue;
    out.push_back({Clock::time_point(std::chrono::microseconds(std::stoll(m[1].str()))), m[2].str(),
                   m[3].str() == "1"});
  }
  return out;
}

std::string bin(const char* name) { return std::string(KLOPFDOG_BIN_DIR) + "/" + name; }

}  // namespace

TEST(Ers7Chain, TheDogTrainsOverTheAuthenticatedLinkHaltsWhenItIsCutAndRemembersAfterwards) {
  const auto dir = test::temp_dir("ers7-chain");
  const std::string key_file = (dir / "link.key").string();
  std::ofstream(key_file) << "# test key\n00112233445566778899aabbccddeeff0123456789abcdef0123456789abcdef\n";
  const auto url = test::test_url(7731);
  test::PipedChild emulator({bin("klopfdog-ers7-emulator"), "--port", "0", "--key-file", key_file,
                             "--no-camera", "--trainer-stdin", "--report-motion"});
  ASSERT_TRUE(emulator.started());
  const auto port = emulator.wait_for(std::regex(R"(listening on 127\.0\.0\.1:(\d+))"), 10s);
  ASSERT_TRUE(port.has_value());
  test::FaultProxy proxy(std::stoi(*port));
  Observer observer(url);
  test::Child brain(
      {test::brain_binary(), "--config", test::config_path("natural-training.yaml"), "--lcm-url", url});
  test::Child body({bin("klopfdog-body"), "--backend", "ers7", "--robot",
                    "127.0.0.1:" + std::to_string(proxy.port()), "--key-file", key_file, "--camera-fps", "0",
                    "--lcm-url", url});
  ASSERT_TRUE(brain.started() && body.started());
  ASSERT_TRUE(observer.wait_for([&] { return observer.frame() && observer.frame()->posture == 0; }, 15s))
      << "no standing dog on SENSOR_FRAME";
  ASSERT_TRUE(observer.wait_for(
      [&] { return observer.link() && observer.link()->state == lcmt_link_health::STATE_UP; }, 2s));

  const auto hands = [&](const char* line) { emulator.write_line(line); };
  hands("press back_middle");  // before training the button does nothing
  observer.pass(1500ms);
  EXPECT_NE(observer.posture(), kSitting);
  hands("release back_middle");
  observer.pass(1000ms);
  for (int i = 0; i < 3; ++i) {  // back_middle, then the chin (the US of sit) 0.2 s later
    hands("press back_middle");
    observer.pass(200ms);
    hands("press chin");
    observer.pass(1000ms);
    hands("release chin");
    hands("release back_middle");
    observer.pass(2500ms);
  }

  hands("hand_at_chest");  // the US of backward: the dog walks backward
  ASSERT_TRUE(observer.wait_for([&] { return observer.action() == actions::kBackward; }, 5s));
  observer.pass(1000ms);
  // A third process on the air sends a forged "sit" (it does not have the session key).
  const std::string forged =
      "python3 -c \"import socket,zlib,struct,os; p=bytes([16,3,0,0,0,0,0,0]); "
      "h=b'KD'+bytes([1,16])+struct.pack('<HHI',len(p),0,50000); f=h+p+os.urandom(16); "
      "s=socket.create_connection(('127.0.0.1'," +
      std::to_string(proxy.injection_port()) +
      ")); s.sendall(f+struct.pack('<I',zlib.crc32(f))); s.close()\"";
  ASSERT_EQ(std::system(forged.c_str()), 0);
  observer.pass(600ms);
  EXPECT_EQ(observer.action(), actions::kBackward) << "the forged sit was ignored";
  EXPECT_NE(observer.posture(), kSitting);

  const auto cut_at = Clock::now();
  proxy.cut();
  observer.pass(1200ms);
  auto halted = Clock::time_point::max();
  for (const auto& m : motion_lines(emulator)) {
    if (m.at > cut_at && m.action == "stop" && halted == Clock::time_point::max()) halted = m.at;
  }
  ASSERT_NE(halted, Clock::time_point::max()) << "the emulated dog never halted";
  const double halt_ms = std::chrono::duration<double, std::milli>(halted - cut_at).count();
  std::printf("cut: the emulated dog was halted %.0f ms after the link went silent\n", halt_ms);
  EXPECT_LE(halt_ms, 500.0);
  proxy.restore();
  ASSERT_TRUE(observer.wait_for(
      [&] {
        return observer.link() && observer.link()->reconnects >= 1 &&
               observer.link()->state == lcmt_link_health::STATE_UP;
      },
      6s));
  EXPECT_TRUE(observer.wait_for([&] { return observer.action() == actions::kBackward; }, 4s))
      << "after reconnecting the dog carries on";
  EXPECT_TRUE(observer.wait_for(
      [&] {
        for (const auto& m : motion_lines(emulator)) {
          if (m.at > halted && m.walking && m.action == "backward") return true;
        }
        return false;
      },
      3s))
      << "the emulated dog walks backward again";

  hands("hand_away");
  observer.pass(1500ms);
  hands("press back_middle");  // the button alone, after the cut: nothing learned was lost
  EXPECT_TRUE(observer.wait_for([&] { return observer.posture() == kSitting; }, 6s))
      << "back_middle alone should make the dog sit";
  hands("release back_middle");
  EXPECT_TRUE(brain.running());
  EXPECT_TRUE(body.running());
  ASSERT_TRUE(observer.link().has_value());
  EXPECT_GE(observer.link()->robot_rejected, 1) << "the robot counted the forgery";
  EXPECT_GT(observer.link()->round_trip_mean_ms, 0.0);
  std::filesystem::remove_all(dir);
}
