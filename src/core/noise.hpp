// Rounding noise (shared/CLI.md, "More of what people paste"): written with p significant
// digits, a number whose magnitude is below 10^(1-p) of the largest magnitude in its group is
// written 0, as it is below what the other numbers of the group show (rpy 30 30 made from a
// quaternion of 17 digits is 30 30 -9.18e-16 in doubles, and written 30 30 0).
//
// The groups are the numbers that say one thing together: a quaternion, an Euler set, a
// rotation matrix (a matrix4's 3x3 alone), an axis (never its angle), a rotation vector, MRP or
// Gibbs vector, a translation, a vector or rate. A form's groups are its row of the form table
// (FormDescriptor::noise); the other output items' are their provider rows (cli/emitter.cpp).
// Times and angles alone (the axis-angle angle, -t angle) are in no group and never zeroed.
//
// This is the rule's one definition: cli::Emitter zeroes every number written by it (the last
// step before the writer), and FormMaker asks it where a canonical rule depends on a zero (the
// quaternion's sign at w = 0, gimbal lock at a proper Euler sequence's middle angle 0), so that
// the numbers written are canonical after zeroing, not before.
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>

namespace rotconv::core {

// A form's groups: bit n of a mask is its number n (0: no group).
using NoiseGroups = std::array<std::uint32_t, 2>;

// 10^(1-p) at p significant digits below 17, else 0 (17 digits write every double exactly:
// nothing is zeroed, as with --lossless).
inline double noise_ratio(int precision) {
  static constexpr double kRatio[] = {1,     1,     1e-1,  1e-2,  1e-3,  1e-4,  1e-5,  1e-6,  1e-7,
                                      1e-8,  1e-9,  1e-10, 1e-11, 1e-12, 1e-13, 1e-14, 1e-15};
  return precision >= 1 && precision < 17 ? kRatio[precision] : 0.0;
}

// Whether x is noise beside a group whose largest magnitude is `largest`: |x| < ratio * largest
// (exactly ratio * largest is kept; with ratio 0 nothing is noise).
inline bool is_noise(double x, double largest, double ratio) { return std::fabs(x) < ratio * largest; }

// The group of numbers 0 to n - 1, n known: loops the compiler unrolls.
template <int N>
inline void zero_noise_first(double* v, double ratio) {
  double largest = std::fabs(v[0]);
  for (int k = 1; k < N; ++k) largest = std::max(largest, std::fabs(v[k]));
  const double floor = ratio * largest;
  for (int k = 0; k < N; ++k)
    if (std::fabs(v[k]) < floor) v[k] = 0;
}

// Writes 0 (never -0) for each number of the group (the bits of `group` in v) that is noise.
inline void zero_noise(double* v, std::uint32_t group, double ratio) {
  // Most groups are numbers 0 to n - 1 (a quaternion, an Euler set, an axis, a matrix, a
  // vector): unrolled, without the bit walk below (convert's cost a record, tests/bench).
  switch (group) {
    case 0b111: return zero_noise_first<3>(v, ratio);
    case 0b1111: return zero_noise_first<4>(v, ratio);
    case 0x1ff: return zero_noise_first<9>(v, ratio);
    default: break;
  }
  double largest = 0;
  for (std::uint32_t m = group; m != 0; m &= m - 1) {
    const double a = std::fabs(v[std::countr_zero(m)]);
    largest = a > largest ? a : largest;
  }
  const double floor = ratio * largest;
  for (std::uint32_t m = group; m != 0; m &= m - 1) {
    double& x = v[std::countr_zero(m)];
    if (std::fabs(x) < floor) x = 0;
  }
}

inline void zero_noise(double* v, const NoiseGroups& groups, double ratio) {
  for (std::uint32_t g : groups)
    if (g != 0) zero_noise(v, g, ratio);
}

}  // namespace rotconv::core
