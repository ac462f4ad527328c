/* SHA-256 (FIPS 180-4) and HMAC-SHA-256 (RFC 2104) for the robot, which has no
 * OpenSSL. Written from the standards' text; checked against their published vectors
 * and against OpenSSL (test/ers7/test_crypto.cpp). C++98, no heap. */
#ifndef KLOPFDOG_PROTOCOL_SHA256_HPP
#define KLOPFDOG_PROTOCOL_SHA256_HPP

#include <stddef.h>
#include <stdint.h>

namespace klopfdog {
namespace protocol {

enum { kSha256Bytes = 32, kSha256BlockBytes = 64 };

class Sha256 {
 public:
  Sha256() { reset(); }
  void reset();
  void update(const uint8_t* data, size_t size);
  void finish(uint8_t digest[kSha256Bytes]);

 private:
  void compress(const uint8_t block[kSha256BlockBytes]);

  uint32_t state_[8];
  uint8_t block_[kSha256BlockBytes];
  size_t block_used_;
  uint64_t total_bytes_;
};

void sha256(const uint8_t* data, size_t size, uint8_t digest[kSha256Bytes]);

/* HMAC-SHA-256, fed in pieces: the key is hashed down first when longer than a block. */
class HmacSha256 {
 public:
  HmacSha256(const uint8_t* key, size_t key_size);
  void update(const uint8_t* data, size_t size) { inner_.update(data, size); }
  void finish(uint8_t mac[kSha256Bytes]);

 private:
  Sha256 inner_;
  uint8_t outer_pad_[kSha256BlockBytes];
};

void hmac_sha256(const uint8_t* key, size_t key_size, const uint8_t* data, size_t size,
                 uint8_t mac[kSha256Bytes]);

/* Compares without an early exit, so the time taken says nothing about where two MACs differ. */
bool equal_in_constant_time(const uint8_t* a, const uint8_t* b, size_t size);

}  // namespace protocol
}  // namespace klopfdog

#endif
