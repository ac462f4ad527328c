// Host only: the files an object opens. mkbin links every object's .bin with
// -Wl,--wrap=fopen -Wl,--wrap=open, so the object's fopen() and open() calls land in
// __wrap_fopen and __wrap_open here, in the runtime (libOPENR.so). They pass the path
// through unchanged unless a path map is set; the emulator's --memory-stick loader sets
// one that serves /MS/... from the stick's directory. Calls made through libstdc++
// (std::ifstream) are not wrapped.
#pragma once

#include <cstddef>
#include <cstdio>

namespace openr_host {

// Writes the host path for an object's `path` into out (size bytes, NUL-terminated) and
// returns true, or returns false to open `path` as given.
using PathMap = bool (*)(const char* path, char* out, std::size_t size);
void set_path_map(PathMap map);  // nullptr: pass everything through (the default)

}  // namespace openr_host

extern "C" {
std::FILE* __wrap_fopen(const char* path, const char* mode);
int __wrap_open(const char* path, int flags, ...);
}
