#include "link_config.hpp"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

namespace klopfdog {
namespace openr {

const char* const kLinkConfigPath = "/MS/OPEN-R/MW/CONF/KLOPFDOG.CFG";

LinkConfig default_link_config() {
  LinkConfig config;
  memset(&config, 0, sizeof config);
  config.camera_fps = 8;
  config.camera_scale = 2;
  return config;
}

namespace {

void trim(char* text) {
  char* start = text;
  while (*start == ' ' || *start == '\t') ++start;
  memmove(text, start, strlen(start) + 1);
  size_t n = strlen(text);
  while (n > 0 && (text[n - 1] == ' ' || text[n - 1] == '\t' || text[n - 1] == '\r' || text[n - 1] == '\n')) {
    text[--n] = '\0';
  }
}

bool parse_int(const char* text, int low, int high, int* value) {
  char* end = 0;
  const long v = strtol(text, &end, 10);
  if (end == text || *end != '\0' || v < low || v > high) return false;
  *value = static_cast<int>(v);
  return true;
}

/* 2..64 hex digits, an even number, into the 32-byte seed (the rest zero). */
bool parse_seed(const char* text, uint8_t seed[32]) {
  const size_t n = strlen(text);
  if (n == 0 || n % 2 != 0 || n > 64) return false;
  memset(seed, 0, 32);
  for (size_t i = 0; i < n; ++i) {
    const char c = text[i];
    const int v = c >= '0' && c <= '9'   ? c - '0'
                  : c >= 'a' && c <= 'f' ? c - 'a' + 10
                  : c >= 'A' && c <= 'F' ? c - 'A' + 10
                                         : -1;
    if (v < 0) return false;
    seed[i / 2] = static_cast<uint8_t>(i % 2 == 0 ? v << 4 : seed[i / 2] | v);
  }
  return true;
}

bool apply(const char* name, const char* value, LinkConfig* config) {
  if (strcmp(name, "key") == 0) {
    config->key_size = protocol::parse_key_text(value, config->key);
    return config->key_size > 0;
  }
  if (strcmp(name, "camera_fps") == 0) return parse_int(value, 0, ers7::kCameraFps, &config->camera_fps);
  if (strcmp(name, "camera_scale") == 0) {
    int scale = 0;
    if (!parse_int(value, 1, 4, &scale) || scale == 3) return false;
    config->camera_scale = scale;
    return true;
  }
  if (strcmp(name, "nonce_seed") == 0) return parse_seed(value, config->nonce_seed);
  if (strcmp(name, "report_motion") == 0) return parse_int(value, 0, 1, &config->report_motion);
  return false;
}

}  // namespace

bool parse_link_config(const char* text, LinkConfig* config, char* error, size_t error_size) {
  char line[256];
  int number = 0;
  while (*text != '\0') {
    const char* end = strchr(text, '\n');
    const size_t length = end ? static_cast<size_t>(end - text) : strlen(text);
    ++number;
    const size_t kept = length < sizeof line - 1 ? length : sizeof line - 1;
    memcpy(line, text, kept);
    line[kept] = '\0';
    text += end ? length + 1 : length;
    char* comment = strchr(line, '#');
    if (comment) *comment = '\0';
    trim(line);
    if (line[0] == '\0') continue;
    char* equals = strchr(line, '=');
    bool ok = equals != 0 && length < sizeof line - 1;
    if (ok) {
      *equals = '\0';
      char* value = equals + 1;
      trim(line);
      trim(value);
      ok = apply(line, value, config);
    }
    if (!ok) {
      snprintf(error, error_size,
               "line %d: expected key, camera_fps, camera_scale, nonce_seed or report_motion = a valid value",
               number);
      return false;
    }
  }
  return true;
}

bool load_link_config(const char* path, LinkConfig* config, char* error, size_t error_size) {
  FILE* file = fopen(path, "r");
  if (file == 0) {
    snprintf(error, error_size, "cannot open %s", path);
    return false;
  }
  static char text[4096]; /* DoInit only: static, so that no stack frame holds 4 kB */
  const size_t n = fread(text, 1, sizeof text - 1, file);
  fclose(file);
  text[n] = '\0';
  return parse_link_config(text, config, error, error_size);
}

}  // namespace openr
}  // namespace klopfdog
