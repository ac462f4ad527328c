#include "pages.hpp"

#include <string>

namespace klopfdog::web {

const PageFile* find_page(std::string_view name) {
  for (const auto& page : page_files())
    if (page.name == name) return &page;
  return nullptr;
}

// The token is one the server found in its invite book (32 hex digits); anything else
// fills in nothing, so that no request can write into a page.
std::string with_token(std::string_view body, std::string_view token) {
  constexpr std::string_view kSlot = "{{k}}";
  const bool plain = token.find_first_not_of("0123456789abcdef") == std::string_view::npos;
  std::string page;
  for (std::size_t from = 0;;) {
    const auto at = body.find(kSlot, from);
    page += body.substr(from, at - from);
    if (at == std::string_view::npos) return page;
    if (plain) page += token;
    from = at + kSlot.size();
  }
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
