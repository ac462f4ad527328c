// An uncompressed tar archive (POSIX ustar) of whole files, for the experimenter's
// download of every session's log: any tar reads it, and it needs no library.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace klopfdog::web {

// Each pair: the name in the archive (at most 99 characters), the file to read.
// A file that cannot be read is left out.
std::string tar_of(const std::vector<std::pair<std::string, std::string>>& files);

}  // namespace klopfdog::web
