#include "klopfdog/study/trace.hpp"

#include <cstdio>

namespace klopfdog::study {

void BrainTrace::header(const Arena& arena) {
  out_ << "t_s";
  for (const auto& input : arena.brain_inputs()) out_ << ",in:" << input;
  for (const auto& action : arena.brain_actions()) out_ << ",m:" << action;
  for (const auto& action : arena.brain_actions()) {
    for (const auto& input : arena.brain_inputs()) out_ << ",w:" << action << ':' << input;
  }
  out_ << ",selected,body_action,posture,x_m,y_m\n";
}

void BrainTrace::row(const Arena& arena, const Observation& now) {
  char number[32];
  const auto put = [&](double value) {
    std::snprintf(number, sizeof number, ",%.6g", value);
    out_ << number;
  };
  std::snprintf(number, sizeof number, "%.3f", now.time_s);
  out_ << number;
  const int inputs = static_cast<int>(arena.brain_inputs().size());
  const int neurons = static_cast<int>(arena.brain_actions().size());
  for (int i = 0; i < inputs; ++i) put(arena.brain_input(i));
  for (int n = 0; n < neurons; ++n) put(arena.activity(n));
  for (int n = 0; n < neurons; ++n) {
    for (int i = 0; i < inputs; ++i) put(arena.net_weight(n, i));
  }
  out_ << ','
       << (now.selected < 0 ? std::string("none")
                            : arena.brain_actions()[static_cast<std::size_t>(now.selected)])
       << ',' << actions::action_name(now.body_action) << ',' << hal::posture_name(now.posture);
  put(now.x_m);
  put(now.y_m);
  out_ << '\n';
}

}  // namespace klopfdog::study
