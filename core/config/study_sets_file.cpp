#include <filesystem>
#include <set>

#include "klopfdog/core/config_file.hpp"
#include "klopfdog/core/yaml_reader.hpp"

namespace klopfdog::core {

namespace {

namespace fs = std::filesystem;

// Reads one configuration a set names; a name that finds nothing is reported at
// the line of the sets file that names it, a bad configuration at its own line.
BrainConfig load_named(const YamlReader& reader, const YAML::Node& node, const std::string& key,
                       const FindConfig& find, std::string& file) {
  file = reader.scalar<std::string>(node, key, "a file name");
  const auto named = find(file);
  if (!named.text) reader.fail(node, key, "names '" + named.file + "', which is not a readable file");
  return parse_brain_config(*named.text, named.file);
}

StudySet parse_set(const YamlReader& reader, const std::string& name, const YAML::Node& node,
                   const FindConfig& find) {
  const auto key = "sets." + name;
  reader.require_map(node, key);
  StudySet set;
  set.name = name;
  std::set<std::string> fields;
  for (const auto& field : node) {
    const auto field_key = reader.key(field.first, key, fields);
    if (field_key == "training")
      set.training = load_named(reader, field.second, key + ".training", find, set.training_file);
    else if (field_key == "finding_us")
      set.finding = load_named(reader, field.second, key + ".finding_us", find, set.finding_file);
    else
      reader.fail(field.first, key + "." + field_key, "unknown key (known: training, finding_us)");
  }
  if (set.training_file.empty())
    reader.fail(node, key + ".training", "missing: the configuration trained with");
  if (set.finding_file.empty())
    reader.fail(node, key + ".finding_us", "missing: the configuration searched with");
  return set;
}

bool plain_name(const std::string& text) {
  if (text.empty() || text.size() > 24) return false;
  for (const char ch : text) {
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-')) return false;
  }
  return true;
}

}  // namespace

StudySets load_study_sets(const std::string& path) {
  const auto base = fs::path(path).parent_path();
  const auto find = [&base](const std::string& name) {
    const auto named = (base / name).lexically_normal();
    NamedConfig config{named.string(), std::nullopt};
    if (fs::is_regular_file(named)) config.text = read_config_text(config.file);
    return config;
  };
  return parse_study_sets(read_config_text(path), path, find);
}

StudySets parse_study_sets(const std::string& yaml_text, const std::string& path, const FindConfig& find) {
  const YamlReader reader(path);
  const YAML::Node root = reader.load(yaml_text);
  if (!root.IsMap()) throw ConfigError(path, 1, "", "a study-sets file is a YAML map with the key 'sets'");
  StudySets study;
  std::string start;
  YAML::Node start_node;
  std::set<std::string> keys;
  for (const auto& entry : root) {
    const auto key = reader.key(entry.first, "", keys);
    if (key == "sets") {
      reader.require_map(entry.second, key);
      std::set<std::string> names;
      for (const auto& set : entry.second) {
        const auto name = reader.key(set.first, "sets", names);
        if (!plain_name(name))
          reader.fail(set.first, "sets", "'" + name + "' is not a set name (1 to 24 of A-Z a-z 0-9 _ -)");
        study.sets.push_back(parse_set(reader, name, set.second, find));
      }
    } else if (key == "start") {
      start = reader.scalar<std::string>(entry.second, key, "a set name");
      start_node = entry.second;
    } else {
      reader.fail(entry.first, key, "unknown key (known: sets, start)");
    }
  }
  if (study.sets.empty()) throw ConfigError(path, 0, "sets", "missing: name at least one behaviour set");
  if (!start.empty()) {
    const auto* found = study.find(start);
    if (!found) reader.fail(start_node, "start", "'" + start + "' is not one of the sets");
    study.start = static_cast<std::size_t>(found - study.sets.data());
  }
  return study;
}

}  // namespace klopfdog::core
