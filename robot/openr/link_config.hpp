/* The robot's side of the link configuration, read from the memory stick at DoInit
 * (MS/OPEN-R/MW/CONF/KLOPFDOG.CFG on the dog):
 *
 *   # klopfdog link
 *   key = 32..128 hex digits      the pre-shared key, the same as the PC's --key-file
 *   camera_fps = 8                 at most this many camera images a second (0: none)
 *   camera_scale = 2               1: 208 x 160, 2: 104 x 80, 4: 52 x 40
 *   nonce_seed = up to 64 hex digits   stirred into the nonce pool (the emulator sets it:
 *                                  its simulated sensors are deterministic, a dog's are not)
 *   report_motion = 0              1: print a "motion ..." line whenever the action, walking
 *                                  or safety state changes (the emulator's --report-motion)
 *
 * Without a valid key the dog refuses every handshake. C++98, no heap. */
#ifndef KLOPFDOG_ROBOT_OPENR_LINK_CONFIG_HPP
#define KLOPFDOG_ROBOT_OPENR_LINK_CONFIG_HPP

#include <stddef.h>
#include <stdint.h>

#include "wire.hpp"

namespace klopfdog {
namespace openr {

struct LinkConfig {
  uint8_t key[protocol::kMaxKeyBytes];
  int key_size; /* 0: no key, no link */
  int camera_fps;
  int camera_scale;
  uint8_t nonce_seed[32]; /* stirred into the nonce pool; zeros when none */
  int report_motion;      /* 1: print motion changes (OSYSPRINT) */
};

/* 8 fps of the 104 x 80 layer, no key. */
LinkConfig default_link_config();
/* Reads `text` (the file's contents) over `config`; false, naming the line in `error`, on a bad line. */
bool parse_link_config(const char* text, LinkConfig* config, char* error, size_t error_size);
bool load_link_config(const char* path, LinkConfig* config, char* error, size_t error_size);

extern const char* const kLinkConfigPath;

}  // namespace openr
}  // namespace klopfdog

#endif
