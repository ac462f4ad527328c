#include "terminal.hpp"

#include <poll.h>
#include <unistd.h>

#include <cstdio>

namespace klopfdog::cli {

RawTerminal::RawTerminal(bool full_screen) : active_(::isatty(0) == 1), full_screen_(full_screen) {
  if (!active_) return;
  ::tcgetattr(0, &saved_);
  termios raw = saved_;
  raw.c_lflag &= static_cast<tcflag_t>(~(ICANON | ECHO));
  raw.c_cc[VMIN] = 0;
  raw.c_cc[VTIME] = 0;
  ::tcsetattr(0, TCSANOW, &raw);
  if (full_screen_) std::fputs("\x1b[?25l\x1b[2J", stdout);
}

RawTerminal::~RawTerminal() {
  if (full_screen_) std::fputs("\x1b[0m\x1b[?25h\n", stdout);
  if (active_) ::tcsetattr(0, TCSANOW, &saved_);
}

int read_key() {
  pollfd fd{0, POLLIN, 0};
  if (::poll(&fd, 1, 0) <= 0) return -1;
  unsigned char c = 0;
  const auto n = ::read(0, &c, 1);
  if (n == 0) return kEndOfInput;
  return n == 1 ? c : -1;
}

}  // namespace klopfdog::cli
