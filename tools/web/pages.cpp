#include "pages.hpp"

namespace klopfdog::web {

const PageFile* find_page(std::string_view name) {
  for (const auto& page : page_files())
    if (page.name == name) return &page;
  return nullptr;
}

std::string_view content_type(std::string_view name) {
  const auto ends = [&](std::string_view tail) {
    return name.size() >= tail.size() && name.substr(name.size() - tail.size()) == tail;
  };
  if (ends(".html")) return "text/html; charset=utf-8";
  if (ends(".css")) return "text/css; charset=utf-8";
  if (ends(".js")) return "text/javascript; charset=utf-8";
  if (ends(".svg")) return "image/svg+xml";
  if (ends(".png")) return "image/png";
  return "application/octet-stream";
}

}  // namespace klopfdog::web
