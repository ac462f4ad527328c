// One line of klopfdog's CSV files (conditioning protocols, trial tables) split into
// its cells. Cells are plain: klopfdog writes no quotes and no comma inside a cell,
// so none are read. A trailing '\r' (a file saved on Windows) is dropped; a line
// ending in ',' has an empty last cell; an empty line has no cells.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace klopfdog::core {

std::vector<std::string> split_csv_line(std::string_view line);

}  // namespace klopfdog::core
