// The PC's random nonces, from OpenSSL, and OpenSSL's HMAC-SHA-256 (EVP_MAC), against
// which test/ers7/test_crypto.cpp checks the robot's own C++98 code (robot/protocol/sha256.hpp).
// The link itself seals with the robot's code, which allocates nothing (ers7_body.cpp).
// One OpenSslMac serves one thread, since it reuses one context.
#pragma once

#include <cstdint>
#include <span>

#include "wire.hpp"

struct evp_mac_st;
struct evp_mac_ctx_st;

namespace klopfdog::ers7_link {

class OpenSslMac final : public protocol::MacFunction {
 public:
  OpenSslMac();
  ~OpenSslMac() override;
  OpenSslMac(const OpenSslMac&) = delete;
  OpenSslMac& operator=(const OpenSslMac&) = delete;

  void hmac(const std::uint8_t* key, std::size_t key_size, const std::uint8_t* const* pieces,
            const std::size_t* sizes, int count, std::uint8_t out[32]) const override;

 private:
  evp_mac_st* mac_;
  evp_mac_ctx_st* context_ = nullptr;  // re-initialised by every hmac() call
};

// Cryptographically random bytes (OpenSSL's RAND_bytes); throws std::runtime_error when it has none.
void random_bytes(std::span<std::uint8_t> out);

// SHA-256 of `data` through OpenSSL (for the agreement tests).
void openssl_sha256(std::span<const std::uint8_t> data, std::uint8_t out[32]);

}  // namespace klopfdog::ers7_link
