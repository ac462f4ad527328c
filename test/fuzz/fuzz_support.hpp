// What the reader fuzz targets share: a broken promise aborts the run with the
// reason, so libFuzzer keeps the input that showed it.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace klopfdog::fuzz {

[[noreturn]] inline void broken(const char* promise, const std::string& detail = "") {
  std::fprintf(stderr, "broken promise: %s%s%s\n", promise, detail.empty() ? "" : ": ", detail.c_str());
  std::abort();
}

// A shipped file the target needs (config/), read once at start.
inline std::string shipped(const std::string& name) {
  std::ifstream in(std::string(KLOPFDOG_CONFIG_DIR) + "/" + name, std::ios::binary);
  if (!in) broken("a shipped configuration is missing", name);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace klopfdog::fuzz
