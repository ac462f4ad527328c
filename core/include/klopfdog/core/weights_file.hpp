// Learned weights on disk: a small, versioned text format that reads back
// bit-exactly (hex floats) and carries a checksum. Saving writes a temporary
// file, syncs it and renames it over the old one, so a crash at any moment leaves
// either the old file or the new one, never a mixture.
#pragma once

#include <stdexcept>
#include <string>

#include "klopfdog/core/network.hpp"

namespace klopfdog::core {

inline constexpr int kWeightsFormatVersion = 1;

class WeightsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::string format_weights(const Network& network, const BrainConfig& config);
void save_weights(const Network& network, const BrainConfig& config, const std::string& path);

// Refuses (WeightsError, naming the file and the problem) a file that is corrupt,
// truncated, of another version, or made for another network; the network is
// then left exactly as it was.
void load_weights(Network& network, const BrainConfig& config, const std::string& path);
void parse_weights(Network& network, const BrainConfig& config, const std::string& text,
                   const std::string& name);

}  // namespace klopfdog::core
