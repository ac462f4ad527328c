// `klopfdog body --backend ers7`: the real dog (or the emulator) over the authenticated
// Wi-Fi link, for the body process. It owns the Ers7Body, logs trainer commands as
// annotations (a real dog's trainer is a person with hands) and publishes the link's
// health on LINK_HEALTH (docs/protocol.md).
#pragma once

#include <chrono>
#include <string>

#include "cli.hpp"
#include "klopfdog/bridge/channels.hpp"
#include "klopfdog/bridge/publisher.hpp"
#include "klopfdog/ers7_link/ers7_body.hpp"
#include "klopfdog/lcmt_link_health.hpp"
#include "klopfdog/lcmt_trainer_command.hpp"

namespace klopfdog::body {

inline constexpr const char* kErs7Usage =
    "       klopfdog body --backend ers7 --robot HOST[:PORT] [--key-file F] [--camera-fps N] [--camera-scale "
    "1|2|4]\n"
    "                     [--seconds S] [--dog NAME] [--lcm-url URL] [--calibration FILE]\n"
    "  --robot       the dog's address (port 59100 unless given)\n"
    "  --key-file    the link's pre-shared key, hex (default: $KLOPFDOG_LINK_KEY_FILE or "
    "~/.klopfdog/link.key)\n"
    "  --camera-fps  camera images a second to ask for (default 8; 0: none)\n"
    "  --camera-scale 2 (default): the 104 x 80 layer; 1: 208 x 160; 4: 52 x 40\n";

// Reads the ers7 options; throws cli::UsageError.
ers7_link::Ers7BodyConfig parse_ers7_options(cli::Arguments& args);

class Ers7Backend {
 public:
  Ers7Backend(ers7_link::Ers7BodyConfig config, bridge::Transport& transport, const std::string& dog);

  ers7_link::Ers7Body& body() { return body_; }
  void annotate(const lcmt_trainer_command& command);
  // Every 500 ms of wall-clock time, and at once when the link's state changes.
  void publish_link_health(std::int64_t utime);

 private:
  std::string robot_;
  ers7_link::Ers7Body body_;
  bridge::Channels channels_;
  bridge::Publisher publisher_;
  lcmt_link_health message_;
  ers7_link::LinkState last_state_ = ers7_link::LinkState::kConnecting;
  std::chrono::steady_clock::time_point next_ = std::chrono::steady_clock::now();
  long long last_bytes_ = 0;
  std::chrono::steady_clock::time_point last_time_ = std::chrono::steady_clock::now();
};

}  // namespace klopfdog::body
