#include "invite_book.hpp"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <stdexcept>

namespace klopfdog::web {

namespace fs = std::filesystem;

namespace {

std::string read_file(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Writes next to the file and renames it over, so a reader never sees half a file.
void write_atomically(const fs::path& path, const std::string& text) {
  const fs::path partial = path.string() + ".tmp";
  {
    std::ofstream out(partial, std::ios::trunc);
    out << text;
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + partial.string());
  }
  fs::rename(partial, path);
}

bool valid_token(const std::string& token) {
  return token.size() == 32 && token.find_first_not_of("0123456789abcdef") == std::string::npos;
}

}  // namespace

std::string new_token() {
  std::random_device source;  // the kernel's random source on Linux
  static const char* digits = "0123456789abcdef";
  std::string token;
  for (int i = 0; i < 8; ++i) {
    const unsigned word = source();
    for (int nibble = 0; nibble < 4; ++nibble) token += digits[(word >> (4 * nibble)) & 0xF];
  }
  return token;
}

bool same_token(std::string_view a, std::string_view b) {
  if (a.size() != b.size() || a.empty()) return false;
  unsigned char difference = 0;
  for (std::size_t i = 0; i < a.size(); ++i) difference |= static_cast<unsigned char>(a[i] ^ b[i]);
  return difference == 0;
}

InviteBook::InviteBook(std::string dir) : dir_(std::move(dir)) {
  fs::create_directories(fs::path(dir_) / "sessions");
  const fs::path token_file = fs::path(dir_) / "experimenter.token";
  if (fs::exists(token_file)) {
    std::istringstream in(read_file(token_file));
    in >> experimenter_;
    if (!valid_token(experimenter_))
      throw std::runtime_error(token_file.string() + ":1: not a token (32 lowercase hex digits)");
  } else {
    experimenter_ = new_token();
    write_atomically(token_file, experimenter_ + "\n");
    fs::permissions(token_file, fs::perms::owner_read | fs::perms::owner_write);
  }
  const fs::path book = fs::path(dir_) / "invites.json";
  if (!fs::exists(book)) return;
  try {
    const auto parsed = nlohmann::json::parse(read_file(book));  // held: a temporary's member would dangle
    for (const auto& entry : parsed.at("invites")) {
      Invite invite{entry.at("token").get<std::string>(), entry.at("label").get<std::string>(),
                    entry.at("participant").get<int>(), entry.at("state").get<std::string>()};
      if (!valid_token(invite.token)) throw std::runtime_error("an invite's token is not a token");
      if (invite.state == "running") invite.state = "ended";  // the program stopped under it
      next_participant_ = std::max(next_participant_, invite.participant + 1);
      invites_.push_back(invite);
    }
  } catch (const std::exception& e) {
    throw std::runtime_error(book.string() + ": " + e.what());
  }
}

const Invite& InviteBook::make(const std::string& label) {
  invites_.push_back({new_token(), label, next_participant_++, "invited"});
  save();
  return invites_.back();
}

const Invite* InviteBook::find(std::string_view token) const {
  for (const auto& invite : invites_)
    if (same_token(invite.token, token)) return &invite;
  return nullptr;
}

bool InviteBook::set_state(std::string_view token, const std::string& state) {
  for (auto& invite : invites_) {
    if (!same_token(invite.token, token)) continue;
    invite.state = state;
    save();
    return true;
  }
  return false;
}

bool InviteBook::erase(std::string_view token) {
  for (auto it = invites_.begin(); it != invites_.end(); ++it) {
    if (!same_token(it->token, token)) continue;
    std::error_code ignored;
    fs::remove(log_path(*it), ignored);
    fs::remove(log_path(*it) + ".partial", ignored);
    invites_.erase(it);
    save();
    return true;
  }
  return false;
}

std::string InviteBook::log_path(const Invite& invite) const {
  return (fs::path(dir_) / "sessions" / (invite.token + ".lcmlog")).string();
}

void InviteBook::save() const {
  auto list = nlohmann::json::array();
  for (const auto& i : invites_)
    list.push_back(
        {{"token", i.token}, {"label", i.label}, {"participant", i.participant}, {"state", i.state}});
  write_atomically(fs::path(dir_) / "invites.json", nlohmann::json{{"invites", list}}.dump(1) + "\n");
}

}  // namespace klopfdog::web
