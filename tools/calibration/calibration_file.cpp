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

void read_touch(const Reader& reader, const YAML::Node& node, const std::string& key, TouchThreshold& out) {
  reader.require_map(node, key);
  std::set<std::string> field_keys;
  for (const auto& field : node) {
    const auto name = reader.key(field.first, key, field_keys);
    if (name == "on")
      out.on = reader.number<int>(field.second, key + ".on");
    else if (name == "off")
      out.off = reader.number<int>(field.second, key + ".off");
    else
      reader.fail(field.first, key + "." + name, "unknown key (known: on, off)");
  }
  if (out.on < 1 || out.on > 255) reader.fail(node, key + ".on", "must be from 1 to 255");
  if (out.off < 0 || out.off > out.on) reader.fail(node, key + ".off", "must be from 0 to on");
}

void read_touch_section(const Reader& reader, const YAML::Node& node, Calibration& c) {
  reader.require_map(node, "touch");
  std::set<std::string> entry_keys;
  for (const auto& entry : node) {
    const auto name = reader.key(entry.first, "touch", entry_keys);
    const auto key = "touch." + name;
    if (name == "head")
      read_touch(reader, entry.second, key, c.head);
    else if (name == "back_front")
      read_touch(reader, entry.second, key, c.back_front);
    else if (name == "back_middle")
      read_touch(reader, entry.second, key, c.back_middle);
    else if (name == "back_rear")
      read_touch(reader, entry.second, key, c.back_rear);
    else
      reader.fail(entry.first, key, "unknown sensor (known: head, back_front, back_middle, back_rear)");
  }
}

void read_chest_section(const Reader& reader, const YAML::Node& node, Calibration& c) {
  reader.require_map(node, "chest");
  static const char* const postures[kPostureCount] = {"standing", "walking", "sitting", "lying", "moving"};
  std::set<std::string> entry_keys;
  for (const auto& entry : node) {
    const auto name = reader.key(entry.first, "chest", entry_keys);
    if (name != "hand_below_m")
      reader.fail(entry.first, "chest." + name, "unknown key (known: hand_below_m)");
    reader.require_map(entry.second, "chest.hand_below_m");
    std::set<std::string> posture_keys;
    for (const auto& posture : entry.second) {
      const auto which = reader.key(posture.first, "chest.hand_below_m", posture_keys);
      const auto key = "chest.hand_below_m." + which;
      int index = -1;
      for (int p = 0; p < kPostureCount; ++p) {
        if (which == postures[p]) index = p;
      }
      if (index < 0)
        reader.fail(posture.first, key, "unknown posture (known: standing, walking, sitting, lying, moving)");
      const double metres = reader.number<double>(posture.second, key);
      if (!(metres >= 0.0 && metres <= 1.0))
        reader.fail(posture.second, key, "must be from 0 to 1 m (0 turns it off)");
      c.chest_hand_below_m[static_cast<std::size_t>(index)] = metres;
    }
  }
}

void read_range(const Reader& reader, const YAML::Node& node, const std::string& key, int& low, int& high) {
  if (!node.IsSequence() || node.size() != 2) reader.fail(node, key, "must be [low, high]");
  low = reader.number<int>(node[0], key);
  high = reader.number<int>(node[1], key);
  if (low < 0 || high > 255 || low > high) reader.fail(node, key, "must satisfy 0 <= low <= high <= 255");
}

void read_ball_section(const Reader& reader, const YAML::Node& node, Calibration& c) {
  reader.require_map(node, "ball");
  std::set<std::string> entry_keys;
  for (const auto& entry : node) {
    const auto name = reader.key(entry.first, "ball", entry_keys);
    const auto key = "ball." + name;
    if (name == "cr")
      read_range(reader, entry.second, key, c.ball.cr_min, c.ball.cr_max);
    else if (name == "cb")
      read_range(reader, entry.second, key, c.ball.cb_min, c.ball.cb_max);
    else if (name == "min_pixels") {
      c.ball.min_pixels = reader.number<int>(entry.second, key);
      if (c.ball.min_pixels < 1) reader.fail(entry.second, key, "must be at least 1");
    } else if (name == "min_area") {
      c.ball.min_area = reader.number<double>(entry.second, key);
      if (!(c.ball.min_area >= 0.0 && c.ball.min_area < 1.0))
        reader.fail(entry.second, key, "must be in [0, 1)");
    } else {
      reader.fail(entry.first, key, "unknown key (known: cr, cb, min_pixels, min_area)");
    }
  }
}

}  // namespace

Calibration parse_calibration(const std::string& yaml_text, const std::string& file) {
  const Reader reader(file);
  const YAML::Node root = reader.load(yaml_text);
  Calibration calibration;
  if (root.IsNull()) return calibration;
  if (!root.IsMap()) throw ConfigError(file, 1, "", "a calibration file is a YAML map");
  std::set<std::string> entry_keys;
  for (const auto& entry : root) {
    const auto name = reader.key(entry.first, "", entry_keys);
    if (name == "robot")
      calibration.robot = reader.scalar<std::string>(entry.second, "robot", "a name");
    else if (name == "touch")
      read_touch_section(reader, entry.second, calibration);
    else if (name == "chest")
      read_chest_section(reader, entry.second, calibration);
    else if (name == "ball")
      read_ball_section(reader, entry.second, calibration);
    else
      reader.fail(entry.first, name, "unknown section (known: robot, touch, chest, ball)");
  }
  return calibration;
}

Calibration load_calibration(const std::string& path) {
  return parse_calibration(core::read_config_text(path), path);
}

}  // namespace klopfdog::hal
