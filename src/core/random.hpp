// Uniform random rotations from a fixed, fully specified generator, so that a seed gives the
// same rotations on every machine and build.
//
// The generator is xoshiro256** (Blackman and Vigna, "Scrambled linear pseudorandom number
// generators", ACM Trans. Math. Softw. 47(4), 2021; the reference code xoshiro256starstar.c),
// its 256-bit state filled from the 64-bit seed by four successive outputs of SplitMix64
// (Steele, Lea and Flood 2014; Vigna's splitmix64.c), as the authors recommend. A double is
// the top 53 bits of an output times 2^-53: uniform on [0, 1) in steps of 2^-53. All of that
// is exact integer arithmetic, and the same everywhere.
//
// A rotation is Shoemake's ("Uniform random rotations", Graphics Gems III, 1992): from three
// such doubles u1, u2, u3, with r1 = sqrt(1 - u1), r2 = sqrt(u1),
//     (w, x, y, z) = (r1 sin 2 pi u2, r1 cos 2 pi u2, r2 sin 2 pi u3, r2 cos 2 pi u3),
// then the canonical sign (core::canonical). This is uniform on SO(3) (the Haar measure): the
// rotation angle theta has density (1 - cos theta) / pi on [0, pi]. sqrt and 1 - u1 are exact
// or correctly rounded (IEEE 754), as is 2 pi u; sin and cos are libm's, which may differ in
// the last bit between C libraries (glibc's are within an ulp): the integer stream is exact
// everywhere, the quaternions as exact as the platform's sin and cos.
#pragma once

#include <array>
#include <cstdint>

#include "core/quaternion.hpp"

namespace rotconv::core {

// SplitMix64: the state advances by 0x9e3779b97f4a7c15, each output a mix of it.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next();

 private:
  std::uint64_t state_;
};

class Xoshiro256StarStar {
 public:
  // State s[0..3] = the first four outputs of SplitMix64(seed). (Never all zero: SplitMix64's
  // outputs are a bijection of successive distinct states.)
  explicit Xoshiro256StarStar(std::uint64_t seed);
  // A given state (must not be all zero), as the reference code's s[4].
  static Xoshiro256StarStar from_state(const std::array<std::uint64_t, 4>& s);

  std::uint64_t next();
  // (next() >> 11) * 2^-53, in [0, 1).
  double next_double();

 private:
  Xoshiro256StarStar() = default;
  std::array<std::uint64_t, 4> s_{};
};

// The next uniformly distributed rotation (three doubles of g), canonical.
Quaternion random_rotation(Xoshiro256StarStar& g);

}  // namespace rotconv::core
