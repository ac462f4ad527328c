// klopfdog plot-brain: the brain's state over time (stimuli, activities, weights,
// actions) as a PNG, from a brain trace CSV (klopfdog teach --trace, klopfdog
// experiment --traces), from a session's LCM log, or live from the LCM channels
// (BRAIN_STATE and SENSOR_FRAME). tools/study/plots.py draws it with matplotlib.
#include <lcm/eventlog.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "cli.hpp"
#include "klopfdog/bridge/channels.hpp"
#include "klopfdog/bridge/inbox.hpp"
#include "klopfdog/bridge/transport.hpp"
#include "klopfdog/lcmt_brain_state.hpp"
#include "klopfdog/lcmt_sensor_frame.hpp"
#include "klopfdog/robot/actions.hpp"
#include "klopfdog/robot/hal.hpp"

namespace {

using namespace klopfdog;

const char* kUsage =
    "usage: klopfdog plot-brain (--trace TRACE.csv | --log SESSION.lcmlog | --live SECONDS) --out PLOT.png\n"
    "                           [--dog NAME] [--lcm-url URL]\n"
    "  Plots the brain's inputs, activities, net weights and actions over time: from a brain trace,\n"
    "  from a session's LCM log, or live from the LCM channels for SECONDS of wall-clock time.\n";

std::string shell_quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// The trace's columns: every input and action name seen, in the order first seen. A
// study session swaps behaviour sets, so its brain states differ in shape; each
// row is written by name, 0 where that state's brain had no such input or action.
struct Columns {
  std::vector<std::string> inputs, actions;
  void add(const lcmt_brain_state& s) {
    for (const auto& name : s.input_names) add_name(inputs, name);
    for (const auto& name : s.action_names) add_name(actions, name);
  }
  static void add_name(std::vector<std::string>& names, const std::string& name) {
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  }
};

int index_of(const std::vector<std::string>& names, const std::string& name) {
  const auto found = std::find(names.begin(), names.end(), name);
  return found == names.end() ? -1 : static_cast<int>(found - names.begin());
}

// Writes brain states as trace rows; the body's action and posture come from the
// latest sensor frame before each state.
class TraceWriter {
 public:
  // Without `columns` (live), the first state's names are the columns.
  TraceWriter(const std::string& path, std::optional<Columns> columns)
      : out_(path), columns_(std::move(columns)) {}
  void frame(const lcmt_sensor_frame& frame) { frame_ = frame; }
  void state(const lcmt_brain_state& s) {
    if (states_++ == 0) write_header(s);
    out_ << static_cast<double>(s.utime) * 1e-6;
    for (const auto& input : columns_->inputs) out_ << ',' << input_value(s, input);
    for (const auto& action : columns_->actions) {
      const int n = index_of(s.action_names, action);
      out_ << ',' << (n < 0 ? 0.0 : s.activity[static_cast<std::size_t>(n)]);
    }
    for (const auto& action : columns_->actions) {
      for (const auto& input : columns_->inputs) out_ << ',' << weight(s, action, input);
    }
    out_ << ',' << s.selected_action << ','
         << actions::action_name(static_cast<actions::Action>(frame_.action)) << ','
         << hal::posture_name(static_cast<hal::Posture>(frame_.posture)) << ",0,0\n";
  }
  int states() const { return states_; }

 private:
  void write_header(const lcmt_brain_state& first) {
    if (!columns_) {
      columns_.emplace();
      columns_->add(first);
    }
    out_ << "t_s";
    for (const auto& input : columns_->inputs) out_ << ",in:" << input;
    for (const auto& action : columns_->actions) out_ << ",m:" << action;
    for (const auto& action : columns_->actions) {
      for (const auto& input : columns_->inputs) out_ << ",w:" << action << ':' << input;
    }
    out_ << ",selected,body_action,posture,x_m,y_m\n";
  }
  static double input_value(const lcmt_brain_state& s, const std::string& input) {
    const int i = index_of(s.input_names, input);
    return i < 0 ? 0.0 : s.inputs[static_cast<std::size_t>(i)];
  }
  static double weight(const lcmt_brain_state& s, const std::string& action, const std::string& input) {
    const int n = index_of(s.action_names, action), i = index_of(s.input_names, input);
    return n < 0 || i < 0 ? 0.0 : s.net_weight[static_cast<std::size_t>(n)][static_cast<std::size_t>(i)];
  }

  std::ofstream out_;
  std::optional<Columns> columns_;
  lcmt_sensor_frame frame_{};
  int states_ = 0;
};

// Every brain state in a log, in order, with the frame before it.
template <class OnFrame, class OnState>
void read_log(const std::string& log_path, const bridge::Channels& channels, OnFrame on_frame,
              OnState on_state) {
  lcm_eventlog_t* log = lcm_eventlog_create(log_path.c_str(), "r");
  if (!log) throw cli::UsageError("cannot read the LCM log " + log_path);
  for (lcm_eventlog_event_t* event = lcm_eventlog_read_next_event(log); event;
       event = lcm_eventlog_read_next_event(log)) {
    const std::string channel(event->channel, static_cast<std::size_t>(event->channellen));
    if (channel == channels.sensor_frame) {
      lcmt_sensor_frame frame;
      if (bridge::decode_recorded(event->data, event->datalen, frame)) on_frame(frame);
    } else if (channel == channels.brain_state) {
      lcmt_brain_state s;
      if (bridge::decode_recorded(event->data, event->datalen, s)) on_state(s);
    }
    lcm_eventlog_free_event(event);
  }
  lcm_eventlog_destroy(log);
}

int trace_from_log(const std::string& log_path, const std::string& dog, const std::string& trace_path) {
  const bridge::Channels channels(dog);
  Columns columns;  // a first pass finds every name, for a log of a session whose set was swapped
  read_log(
      log_path, channels, [](const lcmt_sensor_frame&) {},
      [&](const lcmt_brain_state& s) { columns.add(s); });
  TraceWriter trace(trace_path, columns);
  read_log(
      log_path, channels, [&](const lcmt_sensor_frame& f) { trace.frame(f); },
      [&](const lcmt_brain_state& s) { trace.state(s); });
  return trace.states();
}

// Listens to a running body and brain for `seconds` of wall-clock time.
int trace_live(double seconds, const std::string& dog, const std::string& url,
               const std::string& trace_path) {
  bridge::LcmTransport transport(bridge::resolve_lcm_url(url));
  const bridge::Channels channels(dog);
  TraceWriter trace(trace_path, std::nullopt);
  bridge::Inbox<lcmt_sensor_frame> frames(&transport, channels.sensor_frame,
                                          [&](const lcmt_sensor_frame& f) { trace.frame(f); });
  bridge::Inbox<lcmt_brain_state> states(&transport, channels.brain_state,
                                         [&](const lcmt_brain_state& s) { trace.state(s); });
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) transport.handle(50);
  return trace.states();
}

// Draws the trace with matplotlib; removes a temporary trace afterwards.
int plot(const std::string& trace, const std::string& out, const std::string& temporary) {
  const std::string command = shell_quoted(KLOPFDOG_PLOT_PYTHON) + " " + shell_quoted(KLOPFDOG_PLOT_SCRIPT) +
                              " brain " + shell_quoted(trace) + " " + shell_quoted(out);
  const int status = std::string(KLOPFDOG_PLOT_PYTHON).empty() ? -1 : std::system(command.c_str());
  if (!temporary.empty()) std::filesystem::remove(temporary);
  if (status != 0) throw std::runtime_error("plotting failed (" + command + ")");
  std::printf("klopfdog plot-brain: %s\n", out.c_str());
  return cli::kExitOk;
}

std::string temporary_trace() {
  return (std::filesystem::temp_directory_path() /
          ("klopfdog-plot-brain-" + std::to_string(::getpid()) + ".csv"))
      .string();
}

// The trace to plot from --log (read now: a bad log is bad input) or --live (heard by the job).
void check_states(int states, const std::string& source, const std::string& temporary) {
  if (states > 0) return;
  std::filesystem::remove(temporary);
  throw cli::UsageError(source + ": no BRAIN_STATE messages");
}

}  // namespace

int main(int argc, char** argv) {
  return cli::run_command("klopfdog plot-brain", kUsage, argc, argv, [](cli::Arguments& args) -> cli::Job {
    const auto trace = args.option("trace", "");
    const auto log = args.option("log", "");
    const double live = std::stod(args.option("live", "0"));
    const auto dog = args.option("dog", "");
    const auto url = args.option("lcm-url", "");
    const auto out = args.option("out", "");
    args.positional();
    const int sources = (trace.empty() ? 0 : 1) + (log.empty() ? 0 : 1) + (live > 0 ? 1 : 0);
    if (out.empty() || sources != 1) throw cli::UsageError("give --out and one of --trace, --log, --live");
    if (!trace.empty()) return [trace, out] { return plot(trace, out, ""); };
    const auto temporary = temporary_trace();
    if (!log.empty()) {
      check_states(trace_from_log(log, dog, temporary), log, temporary);
      return [temporary, out] { return plot(temporary, out, temporary); };
    }
    return [=] {
      check_states(trace_live(live, dog, url, temporary), "the live channels", temporary);
      return plot(temporary, out, temporary);
    };
  });
}
