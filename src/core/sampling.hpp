// resample's sample times, exactly: the grid t0, t0 + s, t0 + 2s, ... of --fps F (s = 1/F),
// --dt S (s = S) and --count N (s = (t_last - t0) / (N - 1)) as rationals, and the text each
// time is written as.
//
// The text of a time (the man page, resample, says it for users):
//   - a time that is a finite decimal (every key time, every --times time, every grid time when
//     s is a finite decimal) is written exactly, in fixed notation, trailing zeros after the
//     point dropped: 1.50 -> 1.5, +1 -> 1, .5 -> 0.5, 1e3 -> 1000;
//   - any other (1/3, t0 + k/30) is rounded to the larger of D decimals, the most any key has,
//     and the decimals that P significant digits give (P = 15, --precision P, or 17 for
//     --lossless): never fewer digits than 15 significant ones, never fewer decimals than the
//     keys have.
#pragma once

#include <cstdint>
#include <optional>

#include "core/decimal.hpp"

namespace rotconv::core {

// t_k = t0 + k s = (a + k p) / q.
class TimeGrid {
 public:
  // Nothing if t0 and s do not fit the exact arithmetic together (s > 0).
  static std::optional<TimeGrid> make(const Rational& t0, const Rational& step);

  // t_k, or nothing where it does not fit.
  std::optional<Rational> at(long k) const {
    std::int64_t kp, n;  // in 64 bits where they fit: the same sums, cheaper checks
    if (small_ && !__builtin_mul_overflow(static_cast<std::int64_t>(k), static_cast<std::int64_t>(p_), &kp) &&
        !__builtin_add_overflow(static_cast<std::int64_t>(a_), kp, &n))
      return Rational{n, q_};
    return wide_at(k);
  }
  // t_k - t0 = k s as the nearest double (for the interpolation, which is given times relative
  // to the first key).
  double offset(long k) const {
    constexpr std::int64_t k53 = std::int64_t{1} << 53;
    std::int64_t kp;
    // Both parts exact in a double: one correctly rounded division, as to_double's.
    if (small_ && q_ < k53 && !__builtin_mul_overflow(static_cast<std::int64_t>(k), static_cast<std::int64_t>(p_), &kp) &&
        kp < k53 && kp > -k53)
      return static_cast<double>(kp) / static_cast<double>(static_cast<std::int64_t>(q_));
    return wide_offset(k);
  }
  const Rational& step() const { return step_; }
  // If s is a finite decimal, every t_k is one: then the most decimals any t_k has.
  std::optional<int> decimals() const { return decimals_; }

 private:
  std::optional<Rational> wide_at(long k) const;
  double wide_offset(long k) const;
  Rational step_;
  Int128 a_ = 0, p_ = 0, q_ = 1;
  bool small_ = false;  // a_ and p_ fit in 64 bits
  std::optional<int> decimals_;
};

// Whether a and b are within a kSampleSnapParts-th of the step of each other: a grid time that
// close to a key's time is that key (tolerances.hpp says why).
bool snaps(const Rational& a, const Rational& b, const Rational& step);

// Writes a sample time t (kFixedBuffer bytes of room) by the rule above: `key_decimals` is D,
// `precision` is P. Returns the end, or nullptr if t does not fit (then write its double).
char* write_time(char* p, const Rational& t, int key_decimals, int precision);

}  // namespace rotconv::core
