#include "sha256.hpp"

#include <string.h>

namespace klopfdog {
namespace protocol {

namespace {

/* FIPS 180-4, 4.2.2: the first 32 bits of the fractional parts of the cube roots of the first 64 primes. */
const uint32_t kRoundConstants[64] = {
    0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4, 0xab1c5ed5,
    0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe, 0x9bdc06a7, 0xc19bf174,
    0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f, 0x4a7484aa, 0x5cb0a9dc, 0x76f988da,
    0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7, 0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967,
    0x27b70a85, 0x2e1b2138, 0x4d2c6dfc, 0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85,
    0xa2bfe8a1, 0xa81a664b, 0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070,
    0x19a4c116, 0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
    0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7, 0xc67178f2};

/* FIPS 180-4, 5.3.3: the initial hash value. */
const uint32_t kInitialState[8] = {0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a,
                                   0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19};

inline uint32_t rotate_right(uint32_t x, int n) { return (x >> n) | (x << (32 - n)); }
inline uint32_t choose(uint32_t x, uint32_t y, uint32_t z) { return (x & y) ^ (~x & z); }
inline uint32_t majority(uint32_t x, uint32_t y, uint32_t z) { return (x & y) ^ (x & z) ^ (y & z); }
inline uint32_t big_sigma0(uint32_t x) {
  return rotate_right(x, 2) ^ rotate_right(x, 13) ^ rotate_right(x, 22);
}
inline uint32_t big_sigma1(uint32_t x) {
  return rotate_right(x, 6) ^ rotate_right(x, 11) ^ rotate_right(x, 25);
}
inline uint32_t small_sigma0(uint32_t x) { return rotate_right(x, 7) ^ rotate_right(x, 18) ^ (x >> 3); }
inline uint32_t small_sigma1(uint32_t x) { return rotate_right(x, 17) ^ rotate_right(x, 19) ^ (x >> 10); }

uint32_t load_big_endian(const uint8_t* p) {
  return (uint32_t(p[0]) << 24) | (uint32_t(p[1]) << 16) | (uint32_t(p[2]) << 8) | uint32_t(p[3]);
}

void store_big_endian(uint32_t v, uint8_t* p) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<uint8_t>(v >> (24 - 8 * i));
}

}  // namespace

void Sha256::reset() {
  memcpy(state_, kInitialState, sizeof state_);
  block_used_ = 0;
  total_bytes_ = 0;
}

void Sha256::compress(const uint8_t block[kSha256BlockBytes]) {
  uint32_t schedule[64];
  for (int t = 0; t < 16; ++t) schedule[t] = load_big_endian(block + 4 * t);
  for (int t = 16; t < 64; ++t) {
    schedule[t] =
        small_sigma1(schedule[t - 2]) + schedule[t - 7] + small_sigma0(schedule[t - 15]) + schedule[t - 16];
  }
  uint32_t a = state_[0], b = state_[1], c = state_[2], d = state_[3];
  uint32_t e = state_[4], f = state_[5], g = state_[6], h = state_[7];
  for (int t = 0; t < 64; ++t) {
    const uint32_t t1 = h + big_sigma1(e) + choose(e, f, g) + kRoundConstants[t] + schedule[t];
    const uint32_t t2 = big_sigma0(a) + majority(a, b, c);
    h = g;
    g = f;
    f = e;
    e = d + t1;
    d = c;
    c = b;
    b = a;
    a = t1 + t2;
  }
  state_[0] += a;
  state_[1] += b;
  state_[2] += c;
  state_[3] += d;
  state_[4] += e;
  state_[5] += f;
  state_[6] += g;
  state_[7] += h;
}

void Sha256::update(const uint8_t* data, size_t size) {
  total_bytes_ += size;
  while (size > 0) {
    const size_t take = size < kSha256BlockBytes - block_used_ ? size : kSha256BlockBytes - block_used_;
    memcpy(block_ + block_used_, data, take);
    block_used_ += take;
    data += take;
    size -= take;
    if (block_used_ == kSha256BlockBytes) {
      compress(block_);
      block_used_ = 0;
    }
  }
}

/* FIPS 180-4, 5.1.1: a 1 bit, zeros, then the message length in bits as 64 bits. */
void Sha256::finish(uint8_t digest[kSha256Bytes]) {
  const uint64_t total_bits = total_bytes_ * 8;
  const uint8_t one_bit = 0x80;
  update(&one_bit, 1);
  const uint8_t zero = 0;
  while (block_used_ != kSha256BlockBytes - 8) update(&zero, 1);
  uint8_t length[8];
  for (int i = 0; i < 8; ++i) length[i] = static_cast<uint8_t>(total_bits >> (56 - 8 * i));
  update(length, 8);
  for (int i = 0; i < 8; ++i) store_big_endian(state_[i], digest + 4 * i);
  reset();
}

void sha256(const uint8_t* data, size_t size, uint8_t digest[kSha256Bytes]) {
  Sha256 hash;
  hash.update(data, size);
  hash.finish(digest);
}

HmacSha256::HmacSha256(const uint8_t* key, size_t key_size) {
  uint8_t block_key[kSha256BlockBytes];
  memset(block_key, 0, sizeof block_key);
  if (key_size > kSha256BlockBytes) {
    sha256(key, key_size, block_key);
  } else if (key_size > 0) {
    memcpy(block_key, key, key_size);
  }
  uint8_t inner_pad[kSha256BlockBytes];
  for (int i = 0; i < kSha256BlockBytes; ++i) {
    inner_pad[i] = static_cast<uint8_t>(block_key[i] ^ 0x36);
    outer_pad_[i] = static_cast<uint8_t>(block_key[i] ^ 0x5c);
  }
  inner_.update(inner_pad, sizeof inner_pad);
}

void HmacSha256::finish(uint8_t mac[kSha256Bytes]) {
  uint8_t inner_digest[kSha256Bytes];
  inner_.finish(inner_digest);
  Sha256 outer;
  outer.update(outer_pad_, sizeof outer_pad_);
  outer.update(inner_digest, sizeof inner_digest);
  outer.finish(mac);
}

void hmac_sha256(const uint8_t* key, size_t key_size, const uint8_t* data, size_t size,
                 uint8_t mac[kSha256Bytes]) {
  HmacSha256 hmac(key, key_size);
  hmac.update(data, size);
  hmac.finish(mac);
}

bool equal_in_constant_time(const uint8_t* a, const uint8_t* b, size_t size) {
  uint8_t difference = 0;
  for (size_t i = 0; i < size; ++i) difference = static_cast<uint8_t>(difference | (a[i] ^ b[i]));
  return difference == 0;
}

}  // namespace protocol
}  // namespace klopfdog
