// A terminal in raw mode for the commands a person types into (teach, study-console):
// keys arrive one at a time without Enter or echo. With no terminal (a pipe from a
// script or a test) the keys are read from standard input just the same.
#pragma once

#include <termios.h>

namespace klopfdog::cli {

class RawTerminal {
 public:
  // `full_screen`: hide the cursor and clear the screen while active.
  explicit RawTerminal(bool full_screen);
  ~RawTerminal();
  RawTerminal(const RawTerminal&) = delete;
  RawTerminal& operator=(const RawTerminal&) = delete;
  bool active() const { return active_; }

 private:
  bool active_;
  bool full_screen_;
  termios saved_{};
};

// The next key on standard input, or -1 when none is waiting; kEndOfInput once
// standard input is closed.
inline constexpr int kEndOfInput = -2;
int read_key();

}  // namespace klopfdog::cli
