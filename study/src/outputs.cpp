#include "klopfdog/study/outputs.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "klopfdog/study/report.hpp"
#include "klopfdog/study/subject.hpp"

namespace klopfdog::study {

namespace {

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string shell_quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string python_command(const std::vector<std::string>& arguments) {
  std::string command = shell_quoted(KLOPFDOG_PLOT_PYTHON) + " " + shell_quoted(KLOPFDOG_PLOT_SCRIPT);
  for (const auto& argument : arguments) command += " " + shell_quoted(argument);
  return command;
}

bool plot_failed(const std::string& command) {
  std::fprintf(stderr,
               "klopfdog: the plots could not be drawn (%s); install python3-matplotlib and python3-scipy\n",
               command.c_str());
  return false;
}

// The sections come on plots.py's stdout, each after a line "@@ NAME".
StatisticsText split_sections(const std::string& text) {
  StatisticsText sections;
  std::string* current = nullptr;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("@@ ", 0) == 0) {
      current = &sections[line.substr(3)];
    } else if (current) {
      *current += line + "\n";
    }
  }
  return sections;
}

bool plot(const std::string& csv, const std::string& dir, bool power, StatisticsText& statistics) {
  std::vector<std::string> arguments{"study", csv, dir};
  if (power) arguments.emplace_back("--power");
  const auto command = python_command(arguments);
  if (std::string(KLOPFDOG_PLOT_PYTHON).empty()) return plot_failed(command);
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return plot_failed(command);
  std::string text;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) text.append(buffer, n);
  if (::pclose(pipe) != 0) return plot_failed(command);
  statistics = split_sections(text);
  return true;
}

bool write_html(const std::string& report, const std::string& html) {
  const auto command = python_command({"html", report, html});
  if (std::system(command.c_str()) == 0) return true;
  std::fprintf(stderr, "klopfdog: report.html could not be written (%s)\n", command.c_str());
  return false;
}

}  // namespace

// Written beside and renamed over: a kill leaves the old file or the new one, never half of one.
void write_csv(const std::vector<study::TrialRow>& rows, const std::string& path) {
  const auto temporary = path + ".tmp";
  {
    std::ofstream out(temporary);
    study::write_table(out, rows);
    if (!out.flush()) throw std::runtime_error("cannot write " + temporary);
  }
  std::filesystem::rename(temporary, path);
}

std::vector<study::TrialRow> read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  return study::read_table(in, path);
}

OutputPaths write_outputs(const std::vector<study::TrialRow>& rows, const std::string& dir,
                          const OutputOptions& options) {
  std::filesystem::create_directories(dir);
  OutputPaths paths;
  paths.csv = dir + "/trials.csv";
  paths.report = dir + "/report.md";
  write_csv(rows, paths.csv);
  StatisticsText statistics;
  paths.plotted = plot(paths.csv, dir, options.power, statistics);
  if (paths.plotted) {
    paths.fig8 = dir + "/fig8.png";
    paths.table2 = dir + "/table2.png";
  }
  const auto report = study::markdown_report(study::summarise(rows), paths.plotted ? "fig8.png" : "",
                                             paths.plotted ? "table2.png" : "", statistics);
  std::ofstream out(paths.report);
  out << report;
  if (!out.flush()) throw std::runtime_error("cannot write " + paths.report);
  out.close();
  if (paths.plotted) {
    paths.html = dir + "/report.html";
    paths.plotted = write_html(paths.report, paths.html);
  }
  return paths;
}

Sweep parse_sweep(const std::string& text) {
  Sweep sweep;
  const auto equals = text.find('=');
  if (equals == std::string::npos || equals == 0)
    throw std::invalid_argument("--sweep must be NAME=V1,V2,...");
  sweep.name = text.substr(0, equals);
  std::istringstream values(text.substr(equals + 1));
  for (std::string value; std::getline(values, value, ',');) {
    SubjectParameters check;
    if (!set_parameter(check, sweep.name, value))
      throw std::invalid_argument("--sweep " + sweep.name + "=" + value + ": unknown name or bad value");
    for (const auto& seen : sweep.values) {
      if (seen == value) throw std::invalid_argument("--sweep: " + value + " given twice");
    }
    sweep.values.push_back(value);
  }
  if (sweep.values.empty()) throw std::invalid_argument("--sweep " + sweep.name + ": no values");
  return sweep;
}

bool write_sweep(const Sweep& sweep, const std::string& dir) {
  std::vector<std::string> arguments{"sweep", dir, sweep.name};
  arguments.insert(arguments.end(), sweep.values.begin(), sweep.values.end());
  const auto command = python_command(arguments);
  if (std::string(KLOPFDOG_PLOT_PYTHON).empty() || std::system(command.c_str()) != 0)
    return plot_failed(command);
  return true;
}

ProgressBar::ProgressBar(std::string what)
    : what_(std::move(what)), terminal_(::isatty(2) == 1), started_(now_s()) {}

void ProgressBar::update(int done, int total) {
  if (!terminal_ || total <= 0) return;
  constexpr int kWidth = 30;
  const int filled = done * kWidth / total;
  const double elapsed = now_s() - started_;
  const double left = done > 0 ? elapsed * (total - done) / done : 0.0;
  std::fprintf(stderr, "\r%s [%s%s] %d/%d  %.0f s elapsed, ~%.0f s left ", what_.c_str(),
               std::string(static_cast<std::size_t>(filled), '#').c_str(),
               std::string(static_cast<std::size_t>(kWidth - filled), '.').c_str(), done, total, elapsed,
               left);
  std::fflush(stderr);
}

void ProgressBar::finish() {
  if (terminal_) std::fputs("\n", stderr);
}

}  // namespace klopfdog::study
