#include "klopfdog/core/yaml_reader.hpp"

#include <fstream>
#include <sstream>

namespace klopfdog::core {

YAML::Node YamlReader::load(const std::string& yaml_text) const {
  try {
    return YAML::Load(yaml_text);
  } catch (const YAML::ParserException& error) {
    throw ConfigError(file_, error.mark.line + 1, "", "not valid YAML: " + error.msg);
  }
}

void YamlReader::fail(const YAML::Node& node, const std::string& key, const std::string& problem) const {
  const int line = node.IsDefined() && node.Mark().line >= 0 ? node.Mark().line + 1 : 0;
  throw ConfigError(file_, line, key, problem);
}

void YamlReader::require_map(const YAML::Node& node, const std::string& key) const {
  if (!node.IsMap()) fail(node, key, "must be a map");
}

std::string YamlReader::key(const YAML::Node& key_node, const std::string& where,
                            std::set<std::string>& seen) const {
  if (!key_node.IsScalar()) fail(key_node, where, "a key must be a word, not a list, a map or empty");
  const std::string& text = key_node.Scalar();
  if (!seen.insert(text).second) fail(key_node, where.empty() ? text : where + "." + text, "given twice");
  return text;
}

std::string read_config_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path, 0, "", "cannot open the file");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace klopfdog::core
