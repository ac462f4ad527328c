// The web pages `klopfdog web` serves: the files of tools/web/pages, built into the
// program (embed_pages.cmake), so that it serves exactly that set, offline.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace klopfdog::web {

struct PageFile {
  std::string_view name;  // the file's name in tools/web/pages
  std::string_view body;
};

const std::vector<PageFile>& page_files();

// The page called `name`, or nullptr when the set has none of that name.
const PageFile* find_page(std::string_view name);
// A page's text with its token filled in where it says {{k}} (the links to its assets).
std::string with_token(std::string_view body, std::string_view token);
// The Content-Type for a page of that name (by its extension).
std::string_view content_type(std::string_view name);

}  // namespace klopfdog::web
