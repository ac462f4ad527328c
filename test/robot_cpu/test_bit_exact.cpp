// What the dog computes, to the last bit, on every CPU: the motion module's joint targets
// and the safety rules' answers over fixed scripts, folded into digests of their IEEE-754
// bit patterns. The digests are fixed here, so the x86 build, the 32-bit build (test/m32)
// and the robot's MIPS build under qemu (preset mipsel) are held to one another: a CPU, a
// compiler or a libm that rounds one target differently fails here, naming the script.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>

#include "klopfdog/robot/motion.hpp"
#include "safety.hpp"

using namespace klopfdog;

namespace {

// FNV-1a over the little-endian bytes of each value, the same on any byte order.
class Digest {
 public:
  void add(std::uint64_t bits) {
    for (int i = 0; i < 8; ++i) {
      hash_ ^= (bits >> (8 * i)) & 0xff;
      hash_ *= 0x100000001b3ULL;
    }
  }
  void add(double value) {
    std::uint64_t bits;
    std::memcpy(&bits, &value, sizeof bits);
    add(bits);
  }
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 0xcbf29ce484222325ULL;
};

struct Step {
  motion::Motion motion;
  int frames;
};

// Every motion and every transition between postures, walks included.
constexpr Step kScript[] = {
    {motion::kStand, 40},         {motion::kWalkForward, 400}, {motion::kStand, 120}, {motion::kSit, 250},
    {motion::kWalkBackward, 400}, {motion::kLie, 300},         {motion::kSit, 250},   {motion::kStand, 250},
    {motion::kLie, 300},          {motion::kWalkForward, 300}, {motion::kStand, 200},
};

std::uint64_t motion_digest(int* frames) {
  motion::MotionGenerator generator(motion::kStand);
  Digest digest;
  double targets[ers7::kJointCount];
  *frames = 0;
  for (const Step& step : kScript) {
    generator.request(step.motion);
    for (int f = 0; f < step.frames; ++f, ++*frames) {
      generator.next_frame(targets);
      for (double t : targets) digest.add(t);
    }
  }
  return digest.value();
}

// A linear congruential generator: the same numbers on every CPU, unlike <random>'s distributions.
class Lcg {
 public:
  double next_unit() {
    state_ = state_ * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state_ >> 11) / 9007199254740992.0;  // [0, 1), 53 bits
  }

 private:
  std::uint64_t state_ = 2004;
};

std::uint64_t safety_digest() {
  Digest digest;
  Lcg lcg;
  openr::FallDetector detector;
  for (int i = 0; i < 5000; ++i) {
    const double g = 9.81 * (0.2 + 1.6 * lcg.next_unit());
    const double tilt = 3.2 * lcg.next_unit(), turn = 6.3 * lcg.next_unit();
    const double forward = g * std::sin(tilt) * std::cos(turn), left = g * std::sin(tilt) * std::sin(turn);
    digest.add(static_cast<std::uint64_t>(detector.add_sample(forward, left, g * std::cos(tilt))));
    digest.add(static_cast<std::uint64_t>(detector.upright_again()));
    if (i % 700 == 0) detector.reset();
  }
  double joints[ers7::kJointCount];
  for (int i = 0; i < 2000; ++i) {
    for (double& j : joints)
      j = motion::clamp_to_limit(static_cast<int>(&j - joints), 4.0 * lcg.next_unit() - 2.0);
    for (double j : joints) digest.add(j);
    digest.add(static_cast<std::uint64_t>(openr::nearest_key_pose(joints)));
  }
  const motion::Pose stand = motion::key_pose(motion::kPoseStand);
  for (int i = 0; i < 400 && !openr::ramp_toward(joints, stand.joints, 0.015); ++i) {
    for (double j : joints) digest.add(j);
  }
  for (double j : joints) digest.add(j);
  return digest.value();
}

}  // namespace

// glibc's sin, cos and acos on x86-64 take fused multiply-adds where the CPU has them, and
// then round 18 of the script's 50,580 targets one or two units in the last place
// differently (at most 4.4e-16 rad). The dog's CPU has no fused multiply-add in o32 code:
// the MIPS build, and x86-64 with GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX2,-FMA, agree to the
// bit. So x86-64 may give either digest; MIPS must give the one without FMA.
constexpr std::uint64_t kMotionDigest = 0xa18e2cda3923d12fULL;
constexpr std::uint64_t kMotionDigestX86Fma = 0x3e4eda8358ae7bb8ULL;

TEST(BitExact, MotionTargetsAreTheSameOnEveryCpu) {
  int frames = 0;
  const std::uint64_t digest = motion_digest(&frames);
  EXPECT_EQ(frames, 2810);
#if defined(__x86_64__)
  if (digest == kMotionDigestX86Fma) return;
#endif
  EXPECT_EQ(digest, kMotionDigest) << std::hex << "motion digest 0x" << digest;
}

TEST(BitExact, SafetyRulesAreTheSameOnEveryCpu) {
  const std::uint64_t digest = safety_digest();
  EXPECT_EQ(digest, 0xa99763a4c4c81aa3ULL) << std::hex << "safety digest 0x" << digest;
}
