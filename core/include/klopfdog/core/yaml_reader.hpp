// Reading klopfdog's YAML files with errors that name the file, the line and the
// key: shared by the brain configuration and the per-robot calibration.
#pragma once

#include <yaml-cpp/yaml.h>

#include <set>
#include <string>

#include "klopfdog/core/config_file.hpp"

namespace klopfdog::core {

class YamlReader {
 public:
  explicit YamlReader(std::string file) : file_(std::move(file)) {}

  // Parses the text; a syntax error becomes a ConfigError at its line.
  YAML::Node load(const std::string& yaml_text) const;

  [[noreturn]] void fail(const YAML::Node& node, const std::string& key, const std::string& problem) const;

  // The node as a T, or a ConfigError saying it must be `kind`.
  template <typename T>
  T scalar(const YAML::Node& node, const std::string& key, const char* kind) const {
    if (!node.IsScalar()) fail(node, key, std::string("must be ") + kind);
    try {
      return node.as<T>();
    } catch (const YAML::Exception&) {
      fail(node, key, std::string("must be ") + kind + ", not '" + node.Scalar() + "'");
    }
  }

  void require_map(const YAML::Node& node, const std::string& key) const;
  // A map entry's key as text, or a ConfigError at it: a key is a word, not a list, a
  // map or nothing (`? [a]: 1`, `~: 1`), and once in its map (yaml-cpp keeps both of
  // a key given twice, and looks up the first). `where` is the map's own key ("" at
  // the top); `seen` collects the map's keys so far.
  std::string key(const YAML::Node& key_node, const std::string& where, std::set<std::string>& seen) const;
  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

// The whole file as text; a ConfigError when it cannot be read.
std::string read_config_text(const std::string& path);

}  // namespace klopfdog::core
