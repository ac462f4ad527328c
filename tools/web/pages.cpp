#include "pages.hpp"

#include <openssl/evp.h>
#include <openssl/sha.h>

#include <set>
#include <string>

namespace klopfdog::web {

const PageFile* find_page(std::string_view name) {
  for (const auto& page : page_files())
    if (page.name == name) return &page;
  return nullptr;
}

namespace {

std::string sha256_base64(std::string_view text) {
  unsigned char digest[SHA256_DIGEST_LENGTH];
  SHA256(reinterpret_cast<const unsigned char*>(text.data()), text.size(), digest);
  unsigned char encoded[4 * ((SHA256_DIGEST_LENGTH + 2) / 3) + 1];
  EVP_EncodeBlock(encoded, digest, SHA256_DIGEST_LENGTH);
  return reinterpret_cast<const char*>(encoded);
}

}  // namespace

// The pages' inline scripts are found and hashed here, once, so that the policy always
// allows exactly the scripts the pages hold and nothing injected beside them.
const std::string& inline_script_sources() {
  static const std::string sources = [] {
    std::set<std::string> hashes;
    for (const auto& page : page_files()) {
      if (content_type(page.name).substr(0, 9) != "text/html") continue;
      for (auto at = page.body.find("<script"); at != std::string_view::npos;
           at = page.body.find("<script", at + 1)) {
        const auto open_end = page.body.find('>', at);
        const auto close = page.body.find("</script>", open_end);
        if (open_end == std::string_view::npos || close == std::string_view::npos) break;
        const auto tag = page.body.substr(at, open_end - at);
        if (tag.find(" src=") != std::string_view::npos) continue;
        hashes.insert("'sha256-" + sha256_base64(page.body.substr(open_end + 1, close - open_end - 1)) + "'");
      }
    }
    std::string joined;
    for (const auto& h : hashes) joined += " " + h;
    return joined;
  }();
  return sources;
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
