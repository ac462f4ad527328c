// Reads a brain's YAML description. Every mistake is reported with the file, the
// line and the key, before anything runs.
#pragma once

#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "klopfdog/core/brain_config.hpp"
#include "klopfdog/core/study_sets.hpp"

namespace klopfdog::core {

class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string file, int line, std::string key, const std::string& problem);
  const std::string& file() const { return file_; }
  int line() const { return line_; }  // 1-based; 0 when the problem has no line
  const std::string& key() const { return key_; }

 private:
  std::string file_;
  int line_;
  std::string key_;
};

BrainConfig load_brain_config(const std::string& path);
BrainConfig parse_brain_config(const std::string& yaml_text, const std::string& name_for_errors);

// Reads a study-sets file and every configuration it names (paths relative to the
// file), with the file, line and key of the first problem.
StudySets load_study_sets(const std::string& path);

// A configuration a study-sets file names: the name errors give it (for files, the
// path) and its text, absent when there is no such configuration.
struct NamedConfig {
  std::string file;
  std::optional<std::string> text;
};
using FindConfig = std::function<NamedConfig(const std::string& name_as_written)>;

// The same from text: `file` names the sets file in errors, `find` supplies each
// configuration it names. Throws ConfigError only.
StudySets parse_study_sets(const std::string& yaml_text, const std::string& file, const FindConfig& find);

// A brain that drives a body may only name what that body has. Throws ConfigError.
void check_names_for_body(const BrainConfig& config, const std::string& file,
                          const std::vector<std::string>& body_actions,
                          const std::vector<std::string>& body_stimuli);

}  // namespace klopfdog::core
