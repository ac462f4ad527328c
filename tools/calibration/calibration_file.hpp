// Reads a robot's calibration file (config/calibration/*.yaml, docs/hal.md) for the
// commands that take one (`klopfdog body`, `klopfdog sim`). It lives above both the HAL,
// which owns the Calibration it fills, and core's YAML reader, so that neither depends
// on the other.
#pragma once

#include <string>

#include "klopfdog/robot/calibration.hpp"

namespace klopfdog::hal {

// Keys left out keep their defaults. Throws core::ConfigError naming the file, the
// line and the key.
Calibration load_calibration(const std::string& path);
Calibration parse_calibration(const std::string& yaml_text, const std::string& name_for_errors);

}  // namespace klopfdog::hal
