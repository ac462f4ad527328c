#include "klopfdog/core/weights_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace klopfdog::core {
namespace {

std::uint64_t fnv1a64(const std::string& text) {
  std::uint64_t hash = 14695981039346656037ull;
  for (unsigned char byte : text) {
    hash ^= byte;
    hash *= 1099511628211ull;
  }
  return hash;
}

std::string hex_double(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%a", value);
  return buffer;
}

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& name : names) out += " " + name;
  return out;
}

std::vector<std::string> action_names(const BrainConfig& config) {
  std::vector<std::string> names;
  for (const auto& neuron : config.neurons) names.push_back(neuron.action);
  return names;
}

void write_all(int fd, const std::string& text, const std::string& path) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw WeightsError(path + ": cannot write: " + std::strerror(errno));
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace

std::string format_weights(const Network& network, const BrainConfig& config) {
  std::ostringstream body;
  body << "klopfdog-weights " << kWeightsFormatVersion << "\n";
  body << "model " << model_name(config.model) << "\n";
  body << "inputs" << join(config.inputs) << "\n";
  body << "actions" << join(action_names(config)) << "\n";
  for (int j = 0; j < network.neurons(); ++j) {
    for (int i = 0; i < network.inputs(); ++i) {
      if (!network.is_learned(j, i)) continue;
      body << "synapse " << config.neurons[static_cast<std::size_t>(j)].action << " "
           << config.inputs[static_cast<std::size_t>(i)] << " " << hex_double(network.excitatory(j, i)) << " "
           << hex_double(network.inhibitory(j, i)) << "\n";
    }
  }
  const std::string text = body.str();
  char end[48];
  std::snprintf(end, sizeof end, "end %016" PRIx64 "\n", fnv1a64(text));
  return text + end;
}

void save_weights(const Network& network, const BrainConfig& config, const std::string& path) {
  const std::string text = format_weights(network, config);
  const std::string temporary = path + ".tmp." + std::to_string(::getpid());
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw WeightsError(temporary + ": cannot create: " + std::strerror(errno));
  try {
    write_all(fd, text, temporary);
    if (::fsync(fd) != 0) throw WeightsError(temporary + ": cannot sync: " + std::strerror(errno));
  } catch (...) {
    ::close(fd);
    ::unlink(temporary.c_str());
    throw;
  }
  ::close(fd);
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    ::unlink(temporary.c_str());
    throw WeightsError(path + ": cannot replace: " + reason);
  }
  // Sync the directory too, so the rename itself survives a power cut.
  auto directory = std::filesystem::path(path).parent_path();
  if (directory.empty()) directory = ".";
  const int dir_fd = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir_fd >= 0) {
    ::fsync(dir_fd);
    ::close(dir_fd);
  }
}

namespace {

// Reads one weights file's text, each problem a WeightsError naming the file and line.
struct WeightsReader {
  const std::string& name;
  const BrainConfig& config;
  Network& network;

  [[noreturn]] void fail(int line, const std::string& problem) const {
    throw WeightsError(name + (line > 0 ? ":" + std::to_string(line) : "") + ": " + problem);
  }

  // The text above the end line, once its checksum matches.
  std::string checked_body(const std::string& text) const {
    const auto end_at = text.rfind("end ");
    if (end_at == std::string::npos || text.empty() || text.back() != '\n') fail(0, "truncated: no end line");
    std::string body = text.substr(0, end_at);
    char expected[32];
    std::snprintf(expected, sizeof expected, "%016" PRIx64, fnv1a64(body));
    if (text.substr(end_at + 4, text.size() - end_at - 5) != expected)
      fail(0, "corrupt: checksum does not match");
    return body;
  }

  void synapse(int number, const std::string& rest, Eigen::MatrixXd& excitatory, Eigen::MatrixXd& inhibitory,
               Eigen::MatrixXi& seen) const {
    std::istringstream fields(rest);
    std::string action, input, e_text, h_text, extra;
    fields >> action >> input >> e_text >> h_text;
    if (h_text.empty() || (fields >> extra))
      fail(number, "a synapse line holds action, input and two weights");
    const int j = config.neuron_index(action);
    const int i = config.input_index(input);
    if (j < 0 || i < 0 || !network.is_learned(j, i))
      fail(number, "no learned synapse " + action + " " + input);
    char* end_e = nullptr;
    char* end_h = nullptr;
    excitatory(j, i) = std::strtod(e_text.c_str(), &end_e);
    inhibitory(j, i) = std::strtod(h_text.c_str(), &end_h);
    if (*end_e != '\0' || *end_h != '\0') fail(number, "a weight is not a number");
    seen(j, i) += 1;
  }

  void header(int number, const std::string& line, const std::string& tag, const std::string& rest) const {
    if (number == 1) {
      if (line != "klopfdog-weights " + std::to_string(kWeightsFormatVersion))
        fail(number, "not a version " + std::to_string(kWeightsFormatVersion) + " klopfdog weights file");
    } else if (tag == "model") {
      if (rest != std::string(" ") + model_name(config.model)) fail(number, "made for model" + rest);
    } else if (tag == "inputs") {
      if (rest != join(config.inputs)) fail(number, "made for other inputs:" + rest);
    } else if (tag == "actions") {
      if (rest != join(action_names(config))) fail(number, "made for other actions:" + rest);
    } else {
      fail(number, "unexpected line '" + line + "'");
    }
  }

  // Every learned synapse exactly once.
  void check_complete(const Eigen::MatrixXi& seen) const {
    for (int j = 0; j < network.neurons(); ++j) {
      for (int i = 0; i < network.inputs(); ++i) {
        if (!network.is_learned(j, i) || seen(j, i) == 1) continue;
        fail(0, "synapse " + config.neurons[static_cast<std::size_t>(j)].action + " " +
                    config.inputs[static_cast<std::size_t>(i)] + " appears " + std::to_string(seen(j, i)) +
                    " times, not once");
      }
    }
  }
};

}  // namespace

void parse_weights(Network& network, const BrainConfig& config, const std::string& text,
                   const std::string& name) {
  const WeightsReader reader{name, config, network};
  Eigen::MatrixXd excitatory = Eigen::MatrixXd::Zero(network.neurons(), network.inputs());
  Eigen::MatrixXd inhibitory = Eigen::MatrixXd::Zero(network.neurons(), network.inputs());
  Eigen::MatrixXi seen = Eigen::MatrixXi::Zero(network.neurons(), network.inputs());
  std::istringstream lines(reader.checked_body(text));
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number) {
    std::istringstream words(line);
    std::string tag, rest;
    words >> tag;
    std::getline(words, rest);
    if (number > 1 && tag == "synapse")
      reader.synapse(number, rest, excitatory, inhibitory, seen);
    else
      reader.header(number, line, tag, rest);
  }
  reader.check_complete(seen);
  try {
    network.set_synapses(excitatory, inhibitory);
  } catch (const std::invalid_argument& problem) {
    reader.fail(0, problem.what());
  }
}

void load_weights(Network& network, const BrainConfig& config, const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw WeightsError(path + ": cannot open");
  std::stringstream text;
  text << in.rdbuf();
  parse_weights(network, config, text.str(), path);
}

}  // namespace klopfdog::core
