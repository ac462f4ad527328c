// The runtime's side of mkbin's -Wl,--wrap=fopen -Wl,--wrap=open (openr_host/ms_files.hpp).
#include "openr_host/ms_files.hpp"

#include <fcntl.h>

#include <limits.h>
#include <atomic>
#include <cstdarg>

namespace openr_host {
namespace {
std::atomic<PathMap> path_map{nullptr};

// The path to open: the map's answer, or the object's own path.
const char* mapped(const char* path, char (&buffer)[PATH_MAX]) {
  const PathMap map = path_map.load();
  if (map != nullptr && path != nullptr && map(path, buffer, sizeof buffer)) return buffer;
  return path;
}
}  // namespace

void set_path_map(PathMap map) { path_map.store(map); }

}  // namespace openr_host

extern "C" std::FILE* __wrap_fopen(const char* path, const char* mode) {
  char buffer[PATH_MAX];
  return std::fopen(openr_host::mapped(path, buffer), mode);
}

extern "C" int __wrap_open(const char* path, int flags, ...) {
  mode_t mode = 0;
  if ((flags & O_CREAT) != 0 || (flags & O_TMPFILE) == O_TMPFILE) {
    va_list args;
    va_start(args, flags);
    mode = static_cast<mode_t>(va_arg(args, int));
    va_end(args);
  }
  char buffer[PATH_MAX];
  return ::open(openr_host::mapped(path, buffer), flags, mode);
}
