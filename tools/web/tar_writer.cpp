#include "tar_writer.hpp"

#include <array>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <sstream>

namespace klopfdog::web {

namespace {

constexpr std::size_t kBlock = 512;

void octal(char* field, std::size_t width, unsigned long long value) {
  std::snprintf(field, width, "%0*llo", static_cast<int>(width - 1), value);
}

std::string header(const std::string& name, std::size_t size) {
  std::array<char, kBlock> h{};
  std::memcpy(h.data(), name.data(), std::min<std::size_t>(name.size(), 99));
  octal(h.data() + 100, 8, 0644);                                                  // mode
  octal(h.data() + 108, 8, 0);                                                     // uid
  octal(h.data() + 116, 8, 0);                                                     // gid
  octal(h.data() + 124, 12, size);                                                 // size
  octal(h.data() + 136, 12, static_cast<unsigned long long>(std::time(nullptr)));  // mtime
  h[156] = '0';                                                                    // a regular file
  std::memcpy(h.data() + 257, "ustar", 6);
  std::memcpy(h.data() + 263, "00", 2);
  std::memset(h.data() + 148, ' ', 8);  // the checksum counts its own field as spaces
  unsigned sum = 0;
  for (const char c : h) sum += static_cast<unsigned char>(c);
  std::snprintf(h.data() + 148, 8, "%06o", sum);
  return std::string(h.data(), h.size());
}

}  // namespace

std::string tar_of(const std::vector<std::pair<std::string, std::string>>& files) {
  std::string archive;
  for (const auto& [name, path] : files) {
    std::ifstream in(path, std::ios::binary);
    if (!in) continue;
    std::stringstream bytes;
    bytes << in.rdbuf();
    const std::string body = bytes.str();
    archive += header(name, body.size());
    archive += body;
    archive.append((kBlock - body.size() % kBlock) % kBlock, '\0');
  }
  archive.append(2 * kBlock, '\0');  // the end: two empty blocks
  return archive;
}

}  // namespace klopfdog::web
