#include "openssl_mac.hpp"

#include <openssl/core_names.h>
#include <openssl/evp.h>
#include <openssl/params.h>
#include <openssl/rand.h>

#include <stdexcept>

namespace klopfdog::ers7_link {

OpenSslMac::OpenSslMac() : mac_(EVP_MAC_fetch(nullptr, "HMAC", nullptr)) {
  if (mac_ == nullptr) throw std::runtime_error("OpenSSL has no HMAC");
  char digest[] = "SHA256";
  const OSSL_PARAM params[] = {OSSL_PARAM_construct_utf8_string(OSSL_MAC_PARAM_DIGEST, digest, 0),
                               OSSL_PARAM_construct_end()};
  context_ = EVP_MAC_CTX_new(mac_);
  if (context_ == nullptr || EVP_MAC_CTX_set_params(context_, params) != 1) {
    EVP_MAC_CTX_free(context_);
    EVP_MAC_free(mac_);
    throw std::runtime_error("OpenSSL cannot make an HMAC context");
  }
}

OpenSslMac::~OpenSslMac() {
  EVP_MAC_CTX_free(context_);
  EVP_MAC_free(mac_);
}

void OpenSslMac::hmac(const std::uint8_t* key, std::size_t key_size, const std::uint8_t* const* pieces,
                      const std::size_t* sizes, int count, std::uint8_t out[32]) const {
  // OpenSSL refuses an empty key; HMAC pads every key with zeros to a block, so one zero byte is the same
  // key.
  const std::uint8_t zero = 0;
  if (key_size == 0) key = &zero, key_size = 1;
  // One context with its digest set once, initialised afresh with the key for every
  // message, rather than one from the heap each time.
  std::size_t written = 0;
  bool ok = EVP_MAC_init(context_, key, key_size, nullptr) == 1;
  for (int i = 0; ok && i < count; ++i) ok = EVP_MAC_update(context_, pieces[i], sizes[i]) == 1;
  ok = ok && EVP_MAC_final(context_, out, &written, 32) == 1 && written == 32;
  // A MAC that could not be computed must never match: all ones is as good as a wrong guess.
  if (!ok) std::fill(out, out + 32, std::uint8_t{0xff});
}

void random_bytes(std::span<std::uint8_t> out) {
  if (RAND_bytes(out.data(), static_cast<int>(out.size())) != 1)
    throw std::runtime_error("OpenSSL has no randomness");
}

void openssl_sha256(std::span<const std::uint8_t> data, std::uint8_t out[32]) {
  unsigned int size = 0;
  if (EVP_Digest(data.data(), data.size(), out, &size, EVP_sha256(), nullptr) != 1 || size != 32) {
    throw std::runtime_error("OpenSSL SHA-256 failed");
  }
}

}  // namespace klopfdog::ers7_link
