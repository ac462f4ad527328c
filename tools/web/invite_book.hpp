// The web study's invitations: one unguessable token per participant and one for the
// experimenter, with each invite's state, kept in --out (invites.json, experimenter.token)
// so that links and finished sessions survive a restart. Written atomically.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace klopfdog::web {

struct Invite {
  std::string token;
  std::string label;    // the experimenter's note on who it is for
  int participant = 0;  // the subject number, in the order the invites were made
  std::string state;    // invited, running, finished, ended, revoked
};

// 32 lowercase hex digits from the system's random source.
std::string new_token();
// Compares in time independent of where the strings differ.
bool same_token(std::string_view a, std::string_view b);

class InviteBook {
 public:
  // Reads DIR/invites.json and DIR/experimenter.token, making them (and DIR) when
  // absent; throws std::runtime_error naming the file and what is wrong with it.
  explicit InviteBook(std::string dir);

  const std::string& experimenter_token() const { return experimenter_; }
  bool is_experimenter(std::string_view token) const { return same_token(token, experimenter_); }
  const Invite& make(const std::string& label);
  const Invite* find(std::string_view token) const;  // nullptr: no such invite
  bool set_state(std::string_view token, const std::string& state);
  bool erase(std::string_view token);
  const std::vector<Invite>& all() const { return invites_; }
  const std::string& dir() const { return dir_; }
  std::string log_path(const Invite& invite) const;

 private:
  void save() const;
  std::string dir_;
  std::string experimenter_;
  std::vector<Invite> invites_;
  int next_participant_ = 0;
};

}  // namespace klopfdog::web
