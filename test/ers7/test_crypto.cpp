// The robot's SHA-256 and HMAC-SHA-256 against the published vectors (FIPS 180-4's
// examples as NIST publishes them, RFC 4231's test cases), and against OpenSSL (the
// PC's side) on random inputs; the CRC-32 against its check value.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "crc32.hpp"
#include "sha256.hpp"
#ifndef KLOPFDOG_ROBOT_SIDE_ONLY  // test/m32 builds the robot's half alone, as a 32-bit program
#include "openssl_mac.hpp"
#endif
#include "wire.hpp"

using namespace klopfdog;
using namespace klopfdog::protocol;

namespace {

std::string hex(const std::uint8_t* bytes, std::size_t size) {
  static const char* digits = "0123456789abcdef";
  std::string out;
  for (std::size_t i = 0; i < size; ++i) out += {digits[bytes[i] >> 4], digits[bytes[i] & 15]};
  return out;
}

std::vector<std::uint8_t> bytes_of(const std::string& text) { return {text.begin(), text.end()}; }

std::string sha256_hex(const std::vector<std::uint8_t>& data) {
  std::uint8_t digest[kSha256Bytes];
  sha256(data.data(), data.size(), digest);
  return hex(digest, sizeof digest);
}

std::string hmac_hex(const std::vector<std::uint8_t>& key, const std::vector<std::uint8_t>& data) {
  std::uint8_t mac[kSha256Bytes];
  hmac_sha256(key.data(), key.size(), data.data(), data.size(), mac);
  return hex(mac, sizeof mac);
}

}  // namespace

TEST(Sha256, Fips180Examples) {
  EXPECT_EQ(sha256_hex(bytes_of("abc")), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex({}), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex(bytes_of("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq")),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256_hex(bytes_of(
                "abcdefghbcdefghicdefghijdefghijkefghijklfghijklmghijklmnhijklmnoijklmnopjklmnopqklmnopq"
                "rlmnopqrsmnopqrstnopqrstu")),
            "cf5b16a778af8380036ce59e7b0492370b249b11e8f07a51afac45037afee9d1");
  EXPECT_EQ(sha256_hex(std::vector<std::uint8_t>(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, PiecesHashAsTheWhole) {
  const auto data =
      bytes_of("The quick brown fox jumps over the lazy dog, again and again and again, past a block");
  for (std::size_t split = 0; split <= data.size(); split += 7) {
    Sha256 hash;
    hash.update(data.data(), split);
    hash.update(data.data() + split, data.size() - split);
    std::uint8_t digest[kSha256Bytes];
    hash.finish(digest);
    EXPECT_EQ(hex(digest, sizeof digest), sha256_hex(data)) << split;
  }
}

TEST(HmacSha256, Rfc4231TestCases) {
  EXPECT_EQ(hmac_hex(std::vector<std::uint8_t>(20, 0x0b), bytes_of("Hi There")),
            "b0344c61d8db38535ca8afceaf0bf12b881dc200c9833da726e9376c2e32cff7");
  EXPECT_EQ(hmac_hex(bytes_of("Jefe"), bytes_of("what do ya want for nothing?")),
            "5bdcc146bf60754e6a042426089575c75a003f089d2739839dec58b964ec3843");
  EXPECT_EQ(hmac_hex(std::vector<std::uint8_t>(20, 0xaa), std::vector<std::uint8_t>(50, 0xdd)),
            "773ea91e36800e46854db8ebd09181a72959098b3ef8c122d9635514ced565fe");
  std::vector<std::uint8_t> key4;
  for (int i = 1; i <= 25; ++i) key4.push_back(static_cast<std::uint8_t>(i));
  EXPECT_EQ(hmac_hex(key4, std::vector<std::uint8_t>(50, 0xcd)),
            "82558a389a443c0ea4cc819899f2083a85f0faa3e578f8077a2e3ff46729665b");
  EXPECT_EQ(
      hmac_hex(std::vector<std::uint8_t>(20, 0x0c), bytes_of("Test With Truncation")).substr(0, 32),
      "a3b6167473100ee06e0c796c2955552b");  // test case 5: truncated to 128 bits, as the protocol's MAC is
  const std::vector<std::uint8_t> long_key(131, 0xaa);
  EXPECT_EQ(hmac_hex(long_key, bytes_of("Test Using Larger Than Block-Size Key - Hash Key First")),
            "60e431591ee0b67f0d8a26aacbf5b77f8e0bc6213728c5140546040f0ee37f54");
  EXPECT_EQ(
      hmac_hex(long_key,
               bytes_of("This is a test using a larger than block-size key and a larger than block-size "
                        "data. The key needs to be hashed before being used by the HMAC algorithm.")),
      "9b09ffa71b942fcb27635fbcd5b0e944bfdc63644f0713938a7f51535c3a35e2");
}

#ifndef KLOPFDOG_ROBOT_SIDE_ONLY
TEST(Crypto, RobotAndOpenSslAgreeOnRandomInputs) {
  std::mt19937 random(20260613);
  const ers7_link::OpenSslMac openssl;
  const BuiltinMac robot;
  for (int trial = 0; trial < 400; ++trial) {
    std::vector<std::uint8_t> key(random() % 150), data(random() % 3000);
    for (auto& b : key) b = static_cast<std::uint8_t>(random());
    for (auto& b : data) b = static_cast<std::uint8_t>(random());
    std::uint8_t ours[32], theirs[32];
    sha256(data.data(), data.size(), ours);
    ers7_link::openssl_sha256(data, theirs);
    ASSERT_EQ(hex(ours, 32), hex(theirs, 32))
        << "SHA-256, trial " << trial << ", " << data.size() << " bytes";
    // In pieces, as the codec feeds it: the label, then the frame.
    const std::size_t split = data.empty() ? 0 : random() % data.size();
    const std::uint8_t* pieces[2] = {data.data(), data.data() + split};
    const std::size_t sizes[2] = {split, data.size() - split};
    robot.hmac(key.data(), key.size(), pieces, sizes, 2, ours);
    openssl.hmac(key.data(), key.size(), pieces, sizes, 2, theirs);
    ASSERT_EQ(hex(ours, 32), hex(theirs, 32))
        << "HMAC, trial " << trial << ", key " << key.size() << " bytes";
  }
}
#endif

TEST(Crc32, CheckValue) {
  const auto data = bytes_of("123456789");
  EXPECT_EQ(crc32(data.data(), data.size()), 0xcbf43926u);
  EXPECT_EQ(crc32(nullptr, 0), 0u);
}

TEST(Crypto, ConstantTimeComparison) {
  const std::uint8_t a[4] = {1, 2, 3, 4}, b[4] = {1, 2, 3, 5};
  EXPECT_TRUE(equal_in_constant_time(a, a, 4));
  EXPECT_FALSE(equal_in_constant_time(a, b, 4));
  EXPECT_TRUE(equal_in_constant_time(a, b, 3));
}
