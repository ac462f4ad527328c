#include "calibration_file.hpp"

#include <set>
#include <string>

#include "klopfdog/core/yaml_reader.hpp"

namespace klopfdog::hal {
namespace {

using core::ConfigError;

class Reader : public core::YamlReader {
 public:
  using YamlReader::YamlReader;
  template <typename T>
  T number(const YAML::Node& node, const std::string& key) const {
    return scalar<T>(node, key, "a number");
  }
};

// Calls visit(name, value) for each entry of the map `node` (at `where`), each key a
// word given once, or throws a ConfigError at the first that is not.
template <class Visit>
void for_each_entry(const Reader& reader, const YAML::Node& node, const std::string& where, Visit visit) {
  reader.require_map(node, where);
  std::set<std::string> seen;
  for (const auto& entry : node) visit(reader.key(entry.first, where, seen), entry.first, entry.second);
}

void read_touch(const Reader& reader, const YAML::Node& node, const std::string& key, TouchThreshold& out) {
  for_each_entry(reader, node, key,
                 [&](const std::string& name, const YAML::Node& at, const YAML::Node& value) {
                   if (name == "on")
                     out.on = reader.number<int>(value, key + ".on");
                   else if (name == "off")
                     out.off = reader.number<int>(value, key + ".off");
                   else
                     reader.fail(at, key + "." + name, "unknown key (known: on, off)");
                 });
  if (out.on < 1 || out.on > 255) reader.fail(node, key + ".on", "must be from 1 to 255");
  if (out.off < 0 || out.off > out.on) reader.fail(node, key + ".off", "must be from 0 to on");
}

void read_touch_section(const Reader& reader, const YAML::Node& node, Calibration& c) {
  for_each_entry(reader, node, "touch",
                 [&](const std::string& name, const YAML::Node& at, const YAML::Node& value) {
                   const auto key = "touch." + name;
                   if (name == "head")
                     read_touch(reader, value, key, c.head);
                   else if (name == "back_front")
                     read_touch(reader, value, key, c.back_front);
                   else if (name == "back_middle")
                     read_touch(reader, value, key, c.back_middle);
                   else if (name == "back_rear")
                     read_touch(reader, value, key, c.back_rear);
                   else
                     reader.fail(at, key, "unknown sensor (known: head, back_front, back_middle, back_rear)");
                 });
}

void read_hand_below(const Reader& reader, const YAML::Node& node, Calibration& c) {
  static const char* const postures[kPostureCount] = {"standing", "walking", "sitting", "lying", "moving"};
  const std::string where = "chest.hand_below_m";
  for_each_entry(
      reader, node, where, [&](const std::string& which, const YAML::Node& at, const YAML::Node& value) {
        const auto key = where + "." + which;
        int index = -1;
        for (int p = 0; p < kPostureCount; ++p) {
          if (which == postures[p]) index = p;
        }
        if (index < 0)
          reader.fail(at, key, "unknown posture (known: standing, walking, sitting, lying, moving)");
        const double metres = reader.number<double>(value, key);
        if (!(metres >= 0.0 && metres <= 1.0))
          reader.fail(value, key, "must be from 0 to 1 m (0 turns it off)");
        c.chest_hand_below_m[static_cast<std::size_t>(index)] = metres;
      });
}

void read_chest_section(const Reader& reader, const YAML::Node& node, Calibration& c) {
  for_each_entry(reader, node, "chest",
                 [&](const std::string& name, const YAML::Node& at, const YAML::Node& value) {
                   if (name != "hand_below_m")
                     reader.fail(at, "chest." + name, "unknown key (known: hand_below_m)");
                   read_hand_below(reader, value, c);
                 });
}

void read_range(const Reader& reader, const YAML::Node& node, const std::string& key, int& low, int& high) {
  if (!node.IsSequence() || node.size() != 2) reader.fail(node, key, "must be [low, high]");
  low = reader.number<int>(node[0], key);
  high = reader.number<int>(node[1], key);
  if (low < 0 || high > 255 || low > high) reader.fail(node, key, "must satisfy 0 <= low <= high <= 255");
}

void read_ball_section(const Reader& reader, const YAML::Node& node, Calibration& c) {
  for_each_entry(reader, node, "ball",
                 [&](const std::string& name, const YAML::Node& at, const YAML::Node& value) {
                   const auto key = "ball." + name;
                   if (name == "cr") {
                     read_range(reader, value, key, c.ball.colour.cr_min, c.ball.colour.cr_max);
                   } else if (name == "cb") {
                     read_range(reader, value, key, c.ball.colour.cb_min, c.ball.colour.cb_max);
                   } else if (name == "min_pixels") {
                     c.ball.colour.min_pixels = reader.number<int>(value, key);
                     if (c.ball.colour.min_pixels < 1) reader.fail(value, key, "must be at least 1");
                   } else if (name == "min_area") {
                     c.ball.min_area = reader.number<double>(value, key);
                     if (!(c.ball.min_area >= 0.0 && c.ball.min_area < 1.0))
                       reader.fail(value, key, "must be in [0, 1)");
                   } else {
                     reader.fail(at, key, "unknown key (known: cr, cb, min_pixels, min_area)");
                   }
                 });
}

}  // namespace

Calibration parse_calibration(const std::string& yaml_text, const std::string& file) {
  const Reader reader(file);
  const YAML::Node root = reader.load(yaml_text);
  Calibration calibration;
  if (root.IsNull()) return calibration;
  if (!root.IsMap()) throw ConfigError(file, 1, "", "a calibration file is a YAML map");
  for_each_entry(reader, root, "",
                 [&](const std::string& name, const YAML::Node& at, const YAML::Node& value) {
                   if (name == "robot")
                     calibration.robot = reader.scalar<std::string>(value, "robot", "a name");
                   else if (name == "touch")
                     read_touch_section(reader, value, calibration);
                   else if (name == "chest")
                     read_chest_section(reader, value, calibration);
                   else if (name == "ball")
                     read_ball_section(reader, value, calibration);
                   else
                     reader.fail(at, name, "unknown section (known: robot, touch, chest, ball)");
                 });
  return calibration;
}

Calibration load_calibration(const std::string& path) {
  return parse_calibration(core::read_config_text(path), path);
}

}  // namespace klopfdog::hal
