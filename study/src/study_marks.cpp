#include "klopfdog/study/study_marks.hpp"

#include <map>
#include <sstream>

namespace klopfdog::study {

namespace {

std::map<std::string, std::string> fields(const std::string& note) {
  std::map<std::string, std::string> out;
  std::istringstream in(note);
  for (std::string item; std::getline(in, item, ';');) {
    const auto equals = item.find('=');
    if (equals != std::string::npos) out[item.substr(0, equals)] = item.substr(equals + 1);
  }
  return out;
}

std::string field(const std::map<std::string, std::string>& f, const std::string& key,
                  const std::string& note) {
  const auto found = f.find(key);
  if (found == f.end()) throw TableError("study mark '" + note + "' has no " + key);
  return found->second;
}

}  // namespace

std::string start_mark(const TrialStart& t) {
  return "event=start;subject=" + std::to_string(t.subject) + ";phase=" + t.phase + ";set=" + t.set +
         ";action=" + t.action + ";us=" + t.us + ";config=" + t.config + ";version=" + t.version;
}

std::string end_mark(bool success) { return std::string("event=end;success=") + (success ? "1" : "0"); }

std::vector<TrialRow> rows_from_marks(const std::vector<StudyMark>& marks) {
  std::vector<TrialRow> rows;
  std::map<std::pair<int, std::string>, int> trials;
  std::map<int, std::string> set_orders;
  bool open = false;
  TrialRow row;
  std::int64_t started = 0;
  for (const auto& mark : marks) {
    const auto f = fields(mark.note);
    const auto event = field(f, "event", mark.note);
    if (event == "start") {
      row = TrialRow{};
      try {
        row.subject = std::stoi(field(f, "subject", mark.note));
      } catch (const std::invalid_argument&) {
        throw TableError("study mark '" + mark.note + "': the subject is not a number");
      }
      row.phase = field(f, "phase", mark.note);
      row.set = field(f, "set", mark.note);
      row.action = field(f, "action", mark.note);
      row.us = field(f, "us", mark.note);
      row.config = field(f, "config", mark.note);
      row.version = field(f, "version", mark.note);
      row.parameters = "person";
      started = mark.utime;
      open = true;
    } else if (event == "end" && open) {
      row.success = field(f, "success", mark.note) == "1" ? 1 : 0;
      row.time_s = static_cast<double>(mark.utime - started) * 1e-6;
      row.trial = ++trials[{row.subject, row.phase}];
      row.judge = row.phase == "training" ? (row.success ? "ok" : "the experimenter marked a failure") : "";
      if (row.phase == "training") {
        auto& order = set_orders[row.subject];
        if (order.find(row.set) == std::string::npos) order += (order.empty() ? "" : "+") + row.set;
      }
      rows.push_back(row);
      open = false;
    }
  }
  for (auto& r : rows)
    r.set_order = set_orders.count(r.subject) ? set_orders[r.subject] : std::string("none");
  sort_rows(rows);
  return rows;
}

}  // namespace klopfdog::study
